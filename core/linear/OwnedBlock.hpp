#pragma once
// The block of a distributed matrix that couples a rank's owned cells with
// each other (rows and columns below nOwnedRows()): what a preconditioner
// factorises on each rank, so that DIC or ILU becomes block Jacobi over the
// ranks (OpenFOAM's processor-local preconditioning), and what a serial
// solver could take. The pattern is built once per pattern of A and the
// values copied when A's change; for a matrix without a partition it is A.
//   linear::OwnedBlock block;              // a solver's member
//   preconditioner->update(block.of(A));
#include "Export.hpp"
#include "linear/CsrMatrix.hpp"

#include <cstdint>
#include <vector>

namespace numels::linear {

class NUMELS_API OwnedBlock {
public:
    /// A itself when all its rows are owned, else the owned block of A.
    const CsrMatrix& of(const CsrMatrix& A);

private:
    CsrMatrix block_;
    std::vector<Index> source_;  ///< A's slot of each of the block's slots
    std::uint64_t pattern_ = 0, values_ = 0;
};

}  // namespace numels::linear
