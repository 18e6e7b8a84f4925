#include "linear/OwnedBlock.hpp"

#include <algorithm>

namespace numels::linear {

const CsrMatrix& OwnedBlock::of(const CsrMatrix& A) {
    const Index m = A.nOwnedRows();
    if (m == A.nRows()) return A;
    const auto start = A.rowStart();
    const auto columns = A.columns();
    if (pattern_ != A.patternId()) {
        std::vector<Index> owner, neighbour;
        for (Index r = 0; r < m; ++r)
            for (Index k = start[r]; k < start[r + 1]; ++k)
                if (columns[k] > r && columns[k] < m) {
                    owner.push_back(r);
                    neighbour.push_back(columns[k]);
                }
        block_.build(m, owner, neighbour);
        // Both patterns are sorted by column within a row: walk them together.
        source_.assign(static_cast<std::size_t>(block_.nNonZeros()), 0);
        const auto blockStart = block_.rowStart();
        const auto blockColumns = block_.columns();
        for (Index r = 0; r < m; ++r) {
            Index k = start[r];
            for (Index b = blockStart[r]; b < blockStart[r + 1]; ++b) {
                while (columns[k] != blockColumns[b]) ++k;
                source_[b] = k;
            }
        }
        pattern_ = A.patternId();
        values_ = 0;
    }
    if (values_ != A.valuesId()) {
        const auto from = A.values();
        auto to = block_.editValues();
        for (std::size_t b = 0; b < source_.size(); ++b) to[b] = from[source_[b]];
        values_ = A.valuesId();
    }
    return block_;
}

}  // namespace numels::linear
