#pragma once
// Race-free per-cell sums of face terms, for the threaded kernels: instead of
// scattering each face's term to its owner and its neighbour (two cells, so
// two threads could write one cell), every cell gathers the terms of its own
// faces, in increasing face order (mesh.cellFaces()). That is the order in
// which a serial loop over faces adds them, so the result is the serial
// scatter's to the bit, for any thread count.
//
//   // div[c] = sum of the outward fluxes: +F where c owns the face, -F where it is the neighbour
//   fvm::gatherFaces(mesh, div, [&](Index f, bool owner) { return owner ? flux[f] : -flux[f]; });
//
// The term of a face is evaluated once per side (twice for an internal face);
// it must not depend on which side asks, other than through `owner`.
#include "Types.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Threads.hpp"

#include <span>

namespace numels::fvm {

/// out[c] += term(f, owner) over the faces f of c in increasing order, owner
/// = (c is f's owner); the cells in parallel.
template <class T, class Term> inline void gatherFaces(const mesh::PolyMesh& mesh, std::span<T> out, Term&& term) {
    const auto& offsets = mesh.cellFaces().offsets();
    const auto& items = mesh.cellFaces().items();
    const auto& own = mesh.owner();
    parallel::forEach(mesh.nCells(), [&](Index c) {
        T acc = out[c];
        for (Index k = offsets[c]; k < offsets[c + 1]; ++k) {
            const Index f = items[k];
            acc += term(f, own[f] == c);
        }
        out[c] = acc;
    });
}

/// As gatherFaces over the internal faces of each cell only (they come
/// first in cellFaces); a kernel adds its boundary faces after, in face order.
template <class T, class Term>
inline void gatherInternalFaces(const mesh::PolyMesh& mesh, std::span<T> out, Term&& term) {
    const auto& offsets = mesh.cellFaces().offsets();
    const auto& items = mesh.cellFaces().items();
    const auto& own = mesh.owner();
    const Index nInternal = mesh.nInternalFaces();
    parallel::forEach(mesh.nCells(), [&](Index c) {
        T acc = out[c];
        for (Index k = offsets[c]; k < offsets[c + 1] && items[k] < nInternal; ++k) {
            const Index f = items[k];
            acc += term(f, own[f] == c);
        }
        out[c] = acc;
    });
}

}  // namespace numels::fvm
