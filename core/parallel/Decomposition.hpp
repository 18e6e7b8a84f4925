#pragma once
// Plugin family `decomposition`: which rank owns each cell of a distributed
// run (OpenFOAM's decomposeParDict method). `metis` (the default: fewest faces
// between ranks for equal cell counts) and `simple` (slabs along x, y, z) are in
// plugins/decomposition. Rank 0 decomposes and broadcasts, so every rank holds
// the same answer.
//   "decomposition": "metis"
//   "decomposition": {"type": "simple", "n": [2, 1, 1]}
#include "Export.hpp"
#include "dictionary/Dict.hpp"
#include "registry/Registry.hpp"

#include <vector>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::parallel {

struct DecompositionContext {};

class NUMELS_API Decomposition {
public:
    using Context = DecompositionContext;
    static constexpr std::string_view family = "decomposition";
    static constexpr std::string_view familyDescription = "how a distributed run splits the mesh (decomposition)";
    virtual ~Decomposition() = default;

    /// The rank of every cell, in [0, nParts).
    virtual std::vector<int> partition(const mesh::PolyMesh& mesh, int nParts) const = 0;
};

}  // namespace numels::parallel

extern template class numels::registry::Registry<numels::parallel::Decomposition>;
