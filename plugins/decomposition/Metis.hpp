#pragma once
// decomposition `metis`: METIS's multilevel k-way graph partitioning of the
// cell graph (Karypis & Kumar, SIAM J. Sci. Comput. 20(1), 1998): equal cell
// counts, fewest faces between ranks. Edges weighted by the number of faces
// between two cells; a fixed seed, so a run decomposes the same way every time.
// The default decomposition.
//   "decomposition": "metis"      {"type": "metis", "imbalance": 1.03}
#include "parallel/Decomposition.hpp"

namespace numels::parallel {

class Metis : public Decomposition {
public:
    Metis(const DecompositionContext& context, const Dict& dict);
    static ParamSpec parameters();
    std::vector<int> partition(const mesh::PolyMesh& mesh, int nParts) const override;

private:
    double imbalance_;
};

}  // namespace numels::parallel
