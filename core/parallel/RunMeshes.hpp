#pragma once
// The meshes of a run. One process solves the mesh the case builds. A
// distributed run decomposes it on rank 0 (the case's `decomposition`),
// every rank cuts its local mesh from it, and only rank 0 keeps the whole
// mesh, to write the output on it.
//   auto meshes = parallel::distributeMesh(theCase.buildMesh(), theCase.dict(), parallel::world());
//   algorithm::TimeLoop loop(theCase, meshes.solved(), dir, log, false, {}, meshes.written());
#include "Export.hpp"
#include "dictionary/Dict.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"

#include <memory>

namespace numels::parallel {

struct RunMeshes {
    std::unique_ptr<mesh::PolyMesh> whole;  ///< the case's mesh (rank 0 only of a distributed run)
    std::unique_ptr<mesh::PolyMesh> local;  ///< this rank's part (none on one process)
    int ranks = 1;
    const mesh::PolyMesh& solved() const { return local ? *local : *whole; }
    /// The mesh output is written on: rank 0's whole mesh of a distributed run, else none.
    const mesh::PolyMesh* written() const { return local ? whole.get() : nullptr; }
};

/// On one process, `whole` itself; on several, each rank's local mesh
/// (collective; every rank passes the same mesh).
NUMELS_API RunMeshes distributeMesh(std::unique_ptr<mesh::PolyMesh> whole, const Dict& caseDict,
                                    const Communicator& comm);

}  // namespace numels::parallel
