#pragma once
// The tetrahedra a cell is cut into for volume integrals of initial values:
// each face fans into triangles about its centre Cf, and each triangle with
// the cell centre C makes a tetrahedron. Neighbouring cells share the
// triangles of their common face, so the tetrahedra of all cells tile the
// mesh without gap or overlap, warped faces included; and their signed
// volumes sum to the cell volume V of MeshGeometry (the fan's area vectors
// sum to Sf whatever the fan point, and sum(Sf) = 0 over a closed cell).
#include "Export.hpp"
#include "Types.hpp"

#include <span>
#include <vector>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::fields {

struct Tetrahedron {
    Vec3 a, b, c, d;
    /// Positive when (b - a, c - a, d - a) is right-handed.
    double signedVolume() const { return (b - a).dot((c - a).cross(d - a)) / 6.0; }
};

/// The tetrahedra of a cell (a = C, b = Cf, then two points of the face),
/// oriented so that a cell that is not inverted has positive volumes.
NUMELS_API void cellTetrahedra(const mesh::PolyMesh& mesh, Index cell, std::vector<Tetrahedron>& tets);

/// n^3 points in each tetrahedron by the collapsed-cube (Duffy) map, with
/// weights that sum to the tetrahedron's absolute volume.
NUMELS_API void tetrahedronSamplePoints(std::span<const Tetrahedron> tets, int n, std::vector<Vec3>& points,
                                        std::vector<double>& weights);

}  // namespace numels::fields
