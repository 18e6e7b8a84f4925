#pragma once
// Reductions over the cells of a mesh that every rank of a distributed run
// agrees on: the cells this process owns (ghosts are other ranks' cells),
// reduced in the thread-count-independent order of ThreadReduce.hpp, then
// over the ranks through the mesh's communicator. On a whole mesh these are
// the plain process-local reductions.
//   const double volume = parallel::sumOverCells(mesh, [&](Index c) { return alpha[c] * V[c]; });
#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/ThreadReduce.hpp"

#include <utility>

namespace numels::parallel {

/// sum of term(c) over the owned cells of every rank (collective).
template <class Term> double sumOverCells(const mesh::PolyMesh& mesh, Term&& term) {
    return mesh.communicator().sum(sum(mesh.nOwnedCells(), std::forward<Term>(term)));
}

/// max of term(c) over the owned cells of every rank (collective; -infinity without cells).
template <class Term> double maxOverCells(const mesh::PolyMesh& mesh, Term&& term) {
    return mesh.communicator().max(max(mesh.nOwnedCells(), std::forward<Term>(term)));
}

}  // namespace numels::parallel
