#pragma once
// Geometry of a PolyMesh as one array per quantity (structure of arrays).
// Faces: area vector Sf and centre Cf by triangle decomposition about the
// point average; cells: volume V and centre C by pyramid decomposition about
// the face-centre average; owner interpolation weight w; delta d (owner to
// neighbour centre, or owner centre to boundary face centre). A cyclic face's
// neighbour sees the face moved by its shift: its volume, centre, d and w
// are those of the neighbour brought next to the owner.
// w uses the distances of the cell centres from the face plane in absolute
// value (OpenFOAM's makeWeights): a centre beyond the plane (a non-convex or
// badly warped cell) still gives a weight in [0, 1].
#include "Export.hpp"
#include "Types.hpp"

#include <span>
#include <vector>

namespace numels::mesh {

class CompactList;

struct NUMELS_API MeshGeometry {
    std::vector<Vec3> Sf;       ///< face area vectors (owner -> neighbour / outward)
    std::vector<Vec3> Cf;       ///< face centres
    std::vector<double> magSf;  ///< |Sf|
    std::vector<Vec3> C;        ///< cell centres
    std::vector<double> V;      ///< cell volumes (signed: negative means inverted)
    std::vector<double> w;      ///< owner weight: phi_f = w phi_P + (1 - w) phi_N; 1 on boundaries
    std::vector<Vec3> d;        ///< C_N - C_P (internal, less a cyclic shift), Cf - C_P (boundary)

    /// `shiftedFaces` (increasing) and `shifts`: the cyclic faces and their
    /// owner-to-neighbour shifts (both empty without cyclic pairs).
    void compute(const std::vector<Vec3>& points, const CompactList& faces, const std::vector<Index>& owner,
                 const std::vector<Index>& neighbour, Index nCells, std::span<const Index> shiftedFaces = {},
                 std::span<const Vec3> shifts = {});
};

/// Area vector and centre of one polygon.
NUMELS_API void faceAreaAndCentre(const std::vector<Vec3>& points, std::span<const Index> face, Vec3& Sf, Vec3& Cf);

}  // namespace numels::mesh
