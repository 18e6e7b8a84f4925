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
// The area moment M_f = integral over f of x x n dA, summed over the same
// triangles as S_f (exact for each planar triangle: c_t x S_t, c_t its
// centroid), sums to zero over every closed cell in exact arithmetic, warped
// faces included: it gives a rigidly moving grid its exact face fluxes
// (RigidGridFlux). Like S_f it is the owner side's on a cyclic face; the
// neighbour side's is M_f + shift x S_f.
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
    std::vector<Vec3> areaMoment;  ///< M_f = integral_f x x n dA (owner -> neighbour / outward n)

    /// `shiftedFaces` (increasing) and `shifts`: the cyclic faces and their
    /// owner-to-neighbour shifts (both empty without cyclic pairs).
    void compute(const std::vector<Vec3>& points, const CompactList& faces, const std::vector<Index>& owner,
                 const std::vector<Index>& neighbour, Index nCells, std::span<const Index> shiftedFaces = {},
                 std::span<const Vec3> shifts = {});
};

/// Area vector and centre of one polygon.
NUMELS_API void faceAreaAndCentre(const std::vector<Vec3>& points, std::span<const Index> face, Vec3& Sf, Vec3& Cf);
/// Area moment integral of x x n dA of one polygon, over the triangles of faceAreaAndCentre.
NUMELS_API Vec3 faceAreaMoment(const std::vector<Vec3>& points, std::span<const Index> face);

}  // namespace numels::mesh
