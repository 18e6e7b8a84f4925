#include "fvm/ConvectionMatrix.hpp"

#include "fields/CellField.hpp"
#include "mesh/PolyMesh.hpp"

#include <vector>

namespace numels::fvm {

void addConvection(const mesh::PolyMesh& mesh, std::span<const double> flux, std::span<const double> beta,
                   const fields::CellField<double>& phi, double scale, LduSystem& eq) {
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    for (Index f = 0; f < mesh.nInternalFaces(); ++f) {
        const double F = scale * flux[f];
        // Weights of the owner and neighbour values in phi_f.
        const double wOwn = flux[f] >= 0 ? 1.0 - beta[f] : beta[f];
        const double wNei = 1.0 - wOwn;
        eq.diag[own[f]] += F * wOwn;
        eq.upper[f] += F * wNei;
        eq.lower[f] -= F * wOwn;
        eq.diag[nei[f]] -= F * wNei;
    }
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
