#pragma once
// decomposition `simple`: n = [nx, ny, nz] slabs (OpenFOAM's simple and
// hierarchical methods): the cells are split by the x of their centres into
// nx slabs of equal count, each slab by y into ny, each of those by z into nz.
// nx ny nz must multiply to the number of ranks; without `n` they are chosen
// from the mesh's extents (the longest side cut most, empty directions of a
// 2-D mesh never). Cheap and predictable, but more faces between ranks than
// metis on anything but a box.
//   "decomposition": {"type": "simple", "n": [4, 1, 1]}
#include "parallel/Decomposition.hpp"

#include <array>

namespace numels::parallel {

class Simple : public Decomposition {
public:
    Simple(const DecompositionContext& context, const Dict& dict);
    static ParamSpec parameters();
    std::vector<int> partition(const mesh::PolyMesh& mesh, int nParts) const override;

    /// The slab counts for `nParts` ranks on `mesh`.
    std::array<int, 3> counts(const mesh::PolyMesh& mesh, int nParts) const;

private:
    std::array<int, 3> n_{0, 0, 0};  ///< all zero: automatic
    std::string where_;
};

}  // namespace numels::parallel
