#include "fvm/GaussGradient.hpp"

#include "fvm/CellGather.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Threads.hpp"

namespace numels::fvm {

void gaussGradient(const mesh::PolyMesh& mesh, std::span<const double> phi, std::span<const double> boundaryValues,
                   std::span<Vec3> grad) {
    const auto& g = mesh.geometry();
    // Raw pointers, captured by value: the loops then keep them in registers.
    const Index* own = mesh.owner().data();
    const Index* nei = mesh.neighbour().data();
    const double* w = g.w.data();
    const Vec3* Sf = g.Sf.data();
    const double* phiC = phi.data();
    const double* phiB = boundaryValues.data();
    const Index nInternal = mesh.nInternalFaces();
    parallel::forEach(mesh.nCells(), [&](Index c) { grad[c].setZero(); });
    gatherFaces<FaceSign::outward>(
        mesh, grad,
        [=](Index f) -> Vec3 {
            const double phiF = w[f] * phiC[own[f]] + (1.0 - w[f]) * phiC[nei[f]];
            return phiF * Sf[f];
        },
        [=](Index f) -> Vec3 { return phiB[f - nInternal] * Sf[f]; });
    parallel::forEach(mesh.nCells(), [&](Index c) { grad[c] /= g.V[c]; });
}

}  // namespace numels::fvm
