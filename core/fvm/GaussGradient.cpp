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
    gatherFaces<FaceSign::outward>(mesh, grad,
        [&](Index f) -> Vec3 {
            const double phiF = g.w[f] * phi[own[f]] + (1.0 - g.w[f]) * phi[nei[f]];
            return phiF * g.Sf[f];
        },
        [&](Index f) -> Vec3 { return boundaryValues[f - nInternal] * g.Sf[f]; });
    parallel::forEach(mesh.nCells(), [&](Index c) { grad[c] /= g.V[c]; });
}

}  // namespace numels::fvm
