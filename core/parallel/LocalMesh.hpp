#pragma once
// A rank's local mesh of a distributed run, cut from the whole mesh by the
// cell ranks of a Decomposition (see MeshPartition for its layout). Every rank
// holds the whole mesh while it cuts its part, so no separate decompose step
// and no files per rank: a case runs on any number of ranks as it is.
//   const auto ranks = decomposition->partition(*mesh, comm.size());
//   auto local = parallel::localMesh(*mesh, ranks, comm);
#include "Export.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/MeshPartition.hpp"

#include <memory>
#include <span>

namespace numels::parallel {

/// The local mesh of `comm.rank()`, its partition attached. Throws
/// InputError if a rank owns no cells.
NUMELS_API std::unique_ptr<mesh::PolyMesh> localMesh(const mesh::PolyMesh& mesh, std::span<const int> cellRank,
                                                     const Communicator& comm);
/// The same for any `rank` of `nRanks` (tests build every rank's part in one process).
NUMELS_API std::unique_ptr<mesh::PolyMesh> localMesh(const mesh::PolyMesh& mesh, std::span<const int> cellRank,
                                                     int rank, int nRanks, const Communicator* comm);

}  // namespace numels::parallel
