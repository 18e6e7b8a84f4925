#pragma once
// Race-free per-cell sums of face terms, for the threaded kernels: instead of
// scattering each face's term to its owner and its neighbour (two cells, so
// two threads could write one cell), every cell gathers the terms of its own
// faces, in increasing face order (mesh.cellFaces()). That is the order in
// which a serial loop over faces adds them, so the result is the serial
// scatter's to the bit, for any thread count. On one thread (or a mesh below
// parallel::grain cells) the loop is that serial scatter, which reads each
// face once: the same sums, faster.
//
//   // div[c] = sum of the outward fluxes: +F where c owns the face, -F where it is its neighbour
//   fvm::gatherFaces<fvm::FaceSign::outward>(mesh, div, [&](Index f) { return flux[f]; },
//                                            [&](Index f) { return flux[f]; });
//
// A face's term is the owner's; the neighbour takes it negated (outward:
// fluxes, divergences, Gauss sums) or as it is (same: sums of |F|, matrix
// diagonals). Terms must be pure functions of the face: the gather evaluates
// an internal face's term once for each of its two cells.
#include "Types.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Threads.hpp"

#include <span>
#include <type_traits>

namespace numels::fvm {

enum class FaceSign {
    outward,  ///< the neighbour takes -term (a flux leaving the owner enters the neighbour)
    same      ///< the neighbour takes +term
};

namespace detail {
// The threaded gathers, out of line: the serial scatters of the callers stay small, tight loops.
template <FaceSign sign, class T, class Internal, class Boundary>
[[gnu::noinline]] void gatherFacesThreaded(const mesh::PolyMesh& mesh, std::span<T> out, Internal& internal,
                                           Boundary& boundary) {
    const auto& own = mesh.owner();
    const Index nInternal = mesh.nInternalFaces();
    constexpr bool outward = sign == FaceSign::outward;
    const auto& offsets = mesh.cellFaces().offsets();
    const auto& items = mesh.cellFaces().items();
    parallel::forEach(mesh.nCells(), [&](Index c) {
        T acc = out[c];
        Index k = offsets[c];
        for (; k < offsets[c + 1] && items[k] < nInternal; ++k) {
            const Index f = items[k];
            if (outward && own[f] != c) acc -= internal(f);  // x - t: the scatter's own operation
            else acc += internal(f);
        }
        for (; k < offsets[c + 1]; ++k) acc += boundary(items[k]);
        out[c] = acc;
    });
}
}  // namespace detail

/// out[c] += (sign of c) internal(f) over the internal faces f of c, then
/// += boundary(f) over its boundary faces, in increasing face order; the
/// cells in parallel.
template <FaceSign sign, class T, class Internal, class Boundary>
inline void gatherFaces(const mesh::PolyMesh& mesh, std::span<T> out, Internal&& internal, Boundary&& boundary) {
    if (!parallel::runsSerially(mesh.nCells())) return detail::gatherFacesThreaded<sign>(mesh, out, internal, boundary);
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const Index nInternal = mesh.nInternalFaces();
    for (Index f = 0; f < nInternal; ++f) {
        const T t = internal(f);
        out[own[f]] += t;
        if constexpr (sign == FaceSign::outward) out[nei[f]] -= t;
        else out[nei[f]] += t;
    }
    for (Index f = nInternal; f < mesh.nFaces(); ++f) out[own[f]] += boundary(f);
}

/// As gatherFaces over the internal faces only (a kernel adds its boundary
/// faces after, in face order, as a serial loop over faces does).
template <FaceSign sign, class T, class Internal>
inline void gatherInternalFaces(const mesh::PolyMesh& mesh, std::span<T> out, Internal&& internal) {
    const auto& own = mesh.owner();
    const Index nInternal = mesh.nInternalFaces();
    constexpr bool outward = sign == FaceSign::outward;
    if (parallel::runsSerially(mesh.nCells())) {
        const auto& nei = mesh.neighbour();
        for (Index f = 0; f < nInternal; ++f) {
            const T t = internal(f);
            out[own[f]] += t;
            if constexpr (outward) out[nei[f]] -= t;
            else out[nei[f]] += t;
        }
        return;
    }
    const auto& offsets = mesh.cellFaces().offsets();
    const auto& items = mesh.cellFaces().items();
    parallel::forEach(mesh.nCells(), [&](Index c) {
        T acc = out[c];
        for (Index k = offsets[c]; k < offsets[c + 1] && items[k] < nInternal; ++k) {
            const Index f = items[k];
            if (outward && own[f] != c) acc -= internal(f);
            else acc += internal(f);
        }
        out[c] = acc;
    });
}

/// Boundary argument of gatherFacesBySide for a kernel that adds its boundary faces itself.
struct NoBoundary {};

/// The general form: internal(f, owner) may differ between the two cells of
/// a face (least-squares vectors); boundary(f) as above, or NoBoundary{}.
template <class T, class Internal, class Boundary>
inline void gatherFacesBySide(const mesh::PolyMesh& mesh, std::span<T> out, Internal&& internal, Boundary&& boundary) {
    const auto& own = mesh.owner();
    const Index nInternal = mesh.nInternalFaces();
    if (parallel::runsSerially(mesh.nCells())) {
        const auto& nei = mesh.neighbour();
        for (Index f = 0; f < nInternal; ++f) {
            const T toOwner = internal(f, true), toNeighbour = internal(f, false);  // both before the stores
            out[own[f]] += toOwner;
            out[nei[f]] += toNeighbour;
        }
        if constexpr (!std::is_same_v<std::decay_t<Boundary>, NoBoundary>)
            for (Index f = nInternal; f < mesh.nFaces(); ++f) out[own[f]] += boundary(f);
        return;
    }
    const auto& offsets = mesh.cellFaces().offsets();
    const auto& items = mesh.cellFaces().items();
    parallel::forEach(mesh.nCells(), [&](Index c) {
        T acc = out[c];
        Index k = offsets[c];
        for (; k < offsets[c + 1] && items[k] < nInternal; ++k) acc += internal(items[k], own[items[k]] == c);
        if constexpr (!std::is_same_v<std::decay_t<Boundary>, NoBoundary>)
            for (; k < offsets[c + 1]; ++k) acc += boundary(items[k]);
        out[c] = acc;
    });
}

}  // namespace numels::fvm
