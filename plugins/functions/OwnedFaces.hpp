#pragma once
// The boundary faces a rank counts in a sum over patches (forces,
// surfaceFieldValue): those whose owner cell it owns. A ghost cell's
// boundary face is counted by the rank that owns the cell, and the faces of
// the `halo` patch belong to no owned cell, so each face of the whole mesh
// is counted once over the ranks (parallel/MeshPartition.hpp). On a whole
// mesh every face counts.
#include "Types.hpp"
#include "mesh/PolyMesh.hpp"

#include <vector>

namespace numels::functions {

/// True if the rank counts boundary face f.
inline bool ownsFace(const mesh::PolyMesh& mesh, Index f) { return mesh.owner()[f] < mesh.nOwnedCells(); }

/// The faces each patch of `mesh` has in the whole mesh (0 for `halo`), the
/// same on every rank; collective.
std::vector<Index> wholePatchSizes(const mesh::PolyMesh& mesh);

}  // namespace numels::functions
