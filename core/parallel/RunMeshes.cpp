#include "parallel/RunMeshes.hpp"

#include "parallel/Decomposition.hpp"
#include "parallel/DecompositionReport.hpp"
#include "parallel/LocalMesh.hpp"

namespace numels::parallel {

RunMeshes distributeMesh(std::unique_ptr<mesh::PolyMesh> whole, const Dict& caseDict, const Communicator& comm) {
    RunMeshes meshes;
    meshes.ranks = comm.size();
    const auto method = makeDecomposition(caseDict);  // its keys checked on every rank
    if (!comm.parallel()) {
        meshes.whole = std::move(whole);
        return meshes;
    }
    // One decomposition for all: rank 0's, whatever a method does with threads or seeds.
    std::vector<int> cellRank(static_cast<std::size_t>(whole->nCells()));
    if (comm.master()) cellRank = method->partition(*whole, comm.size());
    comm.broadcast(std::as_writable_bytes(std::span<int>(cellRank)), 0);
    meshes.local = localMesh(*whole, cellRank, comm);
    if (comm.master()) meshes.whole = std::move(whole);
    return meshes;
}

}  // namespace numels::parallel
