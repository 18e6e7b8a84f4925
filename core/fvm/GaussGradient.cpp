#include "fvm/GaussGradient.hpp"

#include "fvm/CellGather.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Threads.hpp"

namespace numels::fvm {

void gaussGradient(const mesh::PolyMesh& mesh, std::span<const double> phi, std::span<const double> boundaryValues,
                   std::span<Vec3> grad) {
    const auto& g = mesh.geometry();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const Index nInternal = mesh.nInternalFaces();
    parallel::forEach(mesh.nCells(), [&](Index c) { grad[c].setZero(); });
    gatherFaces(mesh, grad, [&](Index f, bool owner) -> Vec3 {
        if (f >= nInternal) return boundaryValues[f - nInternal] * g.Sf[f];
        const double phiF = g.w[f] * phi[own[f]] + (1.0 - g.w[f]) * phi[nei[f]];
        const Vec3 flux = phiF * g.Sf[f];
        return owner ? flux : Vec3(-flux);
    });
    parallel::forEach(mesh.nCells(), [&](Index c) { grad[c] /= g.V[c]; });
}

}  // namespace numels::fvm
