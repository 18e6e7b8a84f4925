#include "fvm/Laplacian.hpp"

#include "InputError.hpp"
#include "fields/CellField.hpp"
#include "fvm/FluxSums.hpp"
#include "fvm/GradientScheme.hpp"
#include "fvm/CellGather.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Threads.hpp"

#include <stdexcept>
#include <vector>

namespace numels::fvm {

namespace {
bool isEmpty(const mesh::Patch& p) { return p.type == mesh::PatchType::empty; }
}  // namespace

Laplacian::Laplacian(const mesh::PolyMesh& mesh, NonOrthogonalCorrection method, const GradientScheme& gradient)
    : mesh_(mesh), gradient_(gradient), split_(mesh, method) {
    if (&gradient.mesh() != &mesh)
        throw std::invalid_argument("Laplacian: the gradient scheme was made for another mesh");
}

void Laplacian::checkSizes(std::span<const double> gamma, const fields::CellField<double>& phi,
                           std::span<const Vec3> gradPhi, bool needsGradient, std::size_t nOut) const {
    const auto nCells = static_cast<std::size_t>(mesh_.nCells());
    if (&phi.mesh() != &mesh_ || gamma.size() != static_cast<std::size_t>(mesh_.nFaces()) || nOut < nCells ||
        (split_.corrects() && needsGradient && gradPhi.size() < nCells))
        throw std::invalid_argument("Laplacian: gamma, phi, its gradient or the result does not match the mesh");
    for (Index p = 0; p < static_cast<Index>(mesh_.patches().size()); ++p)
        if (!phi.hasBoundary(p))
            throw InputError("field " + phi.name() + " has no condition on patch \"" + mesh_.patches()[p].name + "\"");
}

double Laplacian::correctionFlux(std::span<const double> gamma, std::span<const Vec3> gradPhi, Index f) const {
    const auto& g = mesh_.geometry();
    const Index o = mesh_.owner()[f], n = mesh_.neighbour()[f];
    const Vec3 gradF = g.w[f] * gradPhi[o] + (1.0 - g.w[f]) * gradPhi[n];
    return gamma[f] * split_.correctionVectors()[f].dot(gradF);
}

template <class Add>
void Laplacian::forEachBoundaryCorrectionFlux(std::span<const double> gamma, const fields::CellField<double>& phi,
                                              std::span<const Vec3> gradPhi, Add&& add) const {
    if (!split_.corrects()) return;
    const auto& own = mesh_.owner();
    const auto& k = split_.correctionVectors();
    for (Index p = 0; p < static_cast<Index>(mesh_.patches().size()); ++p) {
        const auto& patch = mesh_.patches()[p];
        // A prescribed normal gradient is already the normal gradient.
        if (isEmpty(patch) || !phi.boundary(p).fixesValue()) continue;
        for (Index f = patch.start; f < patch.start + patch.size; ++f) add(f, gamma[f] * k[f].dot(gradPhi[own[f]]));
    }
}

template <class Use>
void Laplacian::forEachBoundaryGradient(const fields::CellField<double>& phi, Use&& use) const {
    thread_local std::vector<double> gi, gb;  // per-thread scratch: no allocation once sized
    for (Index p = 0; p < static_cast<Index>(mesh_.patches().size()); ++p) {
        const auto& patch = mesh_.patches()[p];
        if (isEmpty(patch)) continue;
        gi.resize(patch.size);
        gb.resize(patch.size);
        phi.boundary(p).gradientCoeffs(gi, gb);
        for (Index i = 0; i < patch.size; ++i) use(patch.start + i, gi[i], gb[i]);
    }
}

void Laplacian::assembleImplicit(std::span<const double> gamma, const fields::CellField<double>& phi, LduSystem& eq,
                                 double scale) const {
    checkSizes(gamma, phi, {}, false, eq.diag.size());
    if (eq.upper.size() != static_cast<std::size_t>(mesh_.nInternalFaces()) || eq.lower.size() != eq.upper.size() ||
        eq.source.size() != eq.diag.size())
        throw std::invalid_argument("Laplacian: the LduSystem is not sized for the mesh (call resize)");
    const auto& g = mesh_.geometry();
    const auto& own = mesh_.owner();
    const auto& a = split_.implicitCoeffs();
    parallel::forEach(mesh_.nInternalFaces(), [&](Index f) {
        const double c = scale * gamma[f] * a[f];
        eq.upper[f] -= c;
        eq.lower[f] -= c;
    });
    gatherInternalFaces<FaceSign::same>(mesh_, std::span<double>(eq.diag),
                        [&](Index f) { return scale * gamma[f] * a[f]; });
    forEachBoundaryGradient(phi, [&](Index f, double gi, double gb) {
        // -F_b = -gamma |S_f| (gi phi_P + gb): gi to the diagonal, gb to the right-hand side.
        const double c = scale * gamma[f] * g.magSf[f];
        eq.diag[own[f]] -= c * gi;
        eq.source[own[f]] += c * gb;
    });
}

void Laplacian::addCorrection(std::span<const double> gamma, const fields::CellField<double>& phi,
                              std::span<const Vec3> gradPhi, std::span<double> source, double scale) const {
    checkSizes(gamma, phi, gradPhi, true, source.size());
    if (!split_.corrects()) return;
    const auto& own = mesh_.owner();
    // The explicit flux leaves the owner and enters the neighbour; -F on the
    // left-hand side is +F on the right.
    gatherInternalFaces<FaceSign::outward>(mesh_, source,
                        [&](Index f) { return scale * correctionFlux(gamma, gradPhi, f); });
    forEachBoundaryCorrectionFlux(gamma, phi, gradPhi, [&](Index f, double flux) { source[own[f]] += scale * flux; });
}

void Laplacian::assemble(std::span<const double> gamma, const fields::CellField<double>& phi,
                         std::span<const Vec3> gradPhi, LduSystem& eq, double scale) const {
    assembleImplicit(gamma, phi, eq, scale);
    addCorrection(gamma, phi, gradPhi, eq.source, scale);
}

void Laplacian::assemble(std::span<const double> gamma, const fields::CellField<double>& phi, LduSystem& eq,
                         double scale) const {
    std::vector<Vec3> grad;
    if (split_.corrects()) {
        grad.assign(mesh_.nCells(), Vec3::Zero());
        gradient_.gradientOf(phi, grad);
    }
    assemble(gamma, phi, grad, eq, scale);
}

void Laplacian::apply(std::span<const double> gamma, const fields::CellField<double>& phi,
                      std::span<const Vec3> gradPhi, std::span<double> result) const {
    checkSizes(gamma, phi, gradPhi, true, result.size());
    thread_local std::vector<double> flux;  // per-thread scratch: no allocation once sized
    flux.resize(static_cast<std::size_t>(mesh_.nFaces()));
    faceFlux(gamma, phi, gradPhi, flux);
    netOutflow(mesh_, flux, result);
}

void Laplacian::faceFlux(std::span<const double> gamma, const fields::CellField<double>& phi,
                         std::span<const Vec3> gradPhi, std::span<double> flux) const {
    checkSizes(gamma, phi, gradPhi, true, static_cast<std::size_t>(mesh_.nCells()));
    const auto& g = mesh_.geometry();
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    const auto& a = split_.implicitCoeffs();
    const bool corrects = split_.corrects();
    parallel::forEach(mesh_.nInternalFaces(), [&](Index f) {
        flux[f] = gamma[f] * a[f] * (phi[nei[f]] - phi[own[f]]);
        if (corrects) flux[f] += correctionFlux(gamma, gradPhi, f);
    });
    std::fill(flux.begin() + mesh_.nInternalFaces(), flux.begin() + mesh_.nFaces(), 0.0);
    forEachBoundaryGradient(phi, [&](Index f, double gi, double gb) {
        flux[f] = gamma[f] * g.magSf[f] * (gi * phi[own[f]] + gb);
    });
    forEachBoundaryCorrectionFlux(gamma, phi, gradPhi, [&](Index f, double F) { flux[f] += F; });
}

void Laplacian::apply(std::span<const double> gamma, const fields::CellField<double>& phi,
                      std::span<double> result) const {
    std::vector<Vec3> grad;
    if (split_.corrects()) {
        grad.assign(mesh_.nCells(), Vec3::Zero());
        gradient_.gradientOf(phi, grad);
    }
    apply(gamma, phi, grad, result);
}

}  // namespace numels::fvm
