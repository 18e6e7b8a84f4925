#include "fvm/ConvectionMatrix.hpp"

#include "fields/CellField.hpp"
#include "fvm/CellGather.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Threads.hpp"

#include <vector>

namespace numels::fvm {

void addConvection(const mesh::PolyMesh& mesh, std::span<const double> flux, std::span<const double> beta,
                   const fields::CellField<double>& phi, double scale, LduSystem& eq) {
    const auto& own = mesh.owner();
    // Weights of the owner and neighbour values in phi_f.
    const auto wOwn = [&](Index f) { return flux[f] >= 0 ? 1.0 - beta[f] : beta[f]; };
    parallel::forEach(mesh.nInternalFaces(), [&](Index f) {
        const double F = scale * flux[f];
        eq.upper[f] += F * (1.0 - wOwn(f));
        eq.lower[f] -= F * wOwn(f);
    });
    gatherFacesBySide(
        mesh, std::span<double>(eq.diag),
        [&](Index f, bool owner) {
            const double F = scale * flux[f];
            return owner ? F * wOwn(f) : -(F * (1.0 - wOwn(f)));
        },
        NoBoundary{});
    // Boundary faces after the internal ones, as a loop over faces adds them.
    thread_local std::vector<double> vi, vb;  // per-thread scratch: no allocation once sized
    for (Index p = 0; p < static_cast<Index>(mesh.patches().size()); ++p) {
        const auto& patch = mesh.patches()[p];
        if (patch.type == mesh::PatchType::empty) continue;
        vi.resize(patch.size);
        vb.resize(patch.size);
        phi.boundary(p).valueCoeffs(vi, vb);
        for (Index i = 0; i < patch.size; ++i) {
            const Index f = patch.start + i;
            const double F = scale * flux[f];
            if (flux[f] >= 0) {
                eq.diag[own[f]] += F;
            } else {
                eq.diag[own[f]] += F * vi[i];
                eq.source[own[f]] -= F * vb[i];
            }
        }
    }
}

}  // namespace numels::fvm
