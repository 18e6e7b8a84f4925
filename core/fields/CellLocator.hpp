#pragma once
// Finds the cell that contains a point: the cell with the nearest centre,
// then a walk across faces towards the point until no face has the point on
// its far side. Exact for convex cells; used to place probes and samples.
#include "Export.hpp"
#include "Types.hpp"

namespace numels::mesh {
class PolyMesh;
}

namespace numels::fields {

/// The cell containing x, or -1 if x is outside the mesh.
NUMELS_API Index findCell(const mesh::PolyMesh& mesh, const Vec3& x);
/// True if x lies in cell c: on the inner side of each of its faces, to the
/// tolerance findCell accepts (so a point on a face lies in both cells).
NUMELS_API bool cellContains(const mesh::PolyMesh& mesh, Index c, const Vec3& x);

}  // namespace numels::fields
