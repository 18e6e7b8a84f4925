#pragma once
// The exact volume of a tetrahedron, or of a cell's tetrahedra
// (CellTetrahedra.hpp), inside a convex region bounded by planes: each plane
// cuts a tetrahedron into a tetrahedron or a prism of three tetrahedra on its
// inside, and the pieces go on to the next plane. Exact for any polyhedral
// cell (its faces' fans make the cell exactly), to round-off.
//   const Plane below{Vec3(0, 0, 1), 0.3};               // z <= 0.3
//   const double f = fractionInside(tets, {&below, 1});  // of the cell
#include "Export.hpp"
#include "fields/CellTetrahedra.hpp"

#include <span>

namespace numels::fields {

/// The half-space normal . x <= offset (normal need not be a unit vector).
struct Plane {
    Vec3 normal;
    double offset;
};

/// Signed volume of the part of t inside every plane (the sign of t's volume).
NUMELS_API double volumeInside(const Tetrahedron& t, std::span<const Plane> planes);

/// Fraction of a cell's volume inside every plane, clamped to [0, 1] against
/// round-off (an inverted or non-convex cell may give values beyond it).
NUMELS_API double fractionInside(std::span<const Tetrahedron> cell, std::span<const Plane> planes);

}  // namespace numels::fields
