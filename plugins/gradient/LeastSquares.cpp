#include "LeastSquares.hpp"

#include "fvm/CellGather.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Threads.hpp"
#include "registry/Registrar.hpp"

#include <Eigen/Eigenvalues>

namespace numels::gradient {

namespace {

bool onEmptyPatch(const mesh::PolyMesh& mesh, Index f) {
    return f >= mesh.nInternalFaces() && mesh.patches()[mesh.patchOfFace(f)].type == mesh::PatchType::empty;
}

/// The inverse of a symmetric positive semi-definite M, or its pseudo-inverse
/// when M is singular to round-off.
Mat3 symmetricInverse(const Mat3& m) {
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(m);
    const Vec3& lambda = eig.eigenvalues();
    const double cut = 1e-10 * lambda.cwiseAbs().maxCoeff();
    Vec3 inv = Vec3::Zero();
    for (int i = 0; i < 3; ++i)
        if (lambda[i] > cut) inv[i] = 1.0 / lambda[i];
    return eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace

LeastSquares::LeastSquares(const fvm::GradientContext& context, const Dict&) : fvm::GradientScheme(context) {
    const auto& g = mesh_.geometry();
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    const Index nInternal = mesh_.nInternalFaces();
    std::vector<Mat3> normal(mesh_.nCells(), Mat3::Zero());
    for (Index f = 0; f < mesh_.nFaces(); ++f) {
        if (onEmptyPatch(mesh_, f)) continue;
        const Mat3 dd = g.d[f] * g.d[f].transpose() / g.d[f].squaredNorm();
        normal[own[f]] += dd;
        if (f < nInternal) normal[nei[f]] += dd;
    }
    const auto empty = emptyProjectors();
    for (std::size_t c = 0; c < empty.size(); ++c) {
        const double s = 0.5 * normal[c].trace();
        normal[c] += (s > 0.0 ? s : 1.0) * empty[c];
    }
    for (auto& m : normal) m = symmetricInverse(m);
    // Round-off in the cell centres must not leave a normal component either.
    for (std::size_t c = 0; c < empty.size(); ++c) normal[c] = (Mat3::Identity() - empty[c]) * normal[c];

    ownerVectors_.assign(mesh_.nFaces(), Vec3::Zero());
    neighbourVectors_.assign(nInternal, Vec3::Zero());
    for (Index f = 0; f < mesh_.nFaces(); ++f) {
        if (onEmptyPatch(mesh_, f)) continue;
        const Vec3 wd = g.d[f] / g.d[f].squaredNorm();
        ownerVectors_[f] = normal[own[f]] * wd;
        // Seen from N the offset is -d and the difference phi_P - phi_N: the same product.
        if (f < nInternal) neighbourVectors_[f] = normal[nei[f]] * wd;
    }
}

ParamSpec LeastSquares::parameters() { return ParamSpec{}; }

void LeastSquares::gradient(std::span<const double> phi, std::span<const double> boundaryValues,
                            std::span<Vec3> grad) const {
    checkSizes(phi, boundaryValues, grad);
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    const Index nInternal = mesh_.nInternalFaces();
    parallel::forEach(mesh_.nCells(), [&](Index c) { grad[c].setZero(); });
    // Empty faces have zero vectors: their values never enter.
    fvm::gatherFacesBySide(
        mesh_, grad,
        [&](Index f, bool owner) -> Vec3 {
            const double jump = phi[nei[f]] - phi[own[f]];
            return jump * (owner ? ownerVectors_[f] : neighbourVectors_[f]);
        },
        [&](Index f) -> Vec3 { return (boundaryValues[f - nInternal] - phi[own[f]]) * ownerVectors_[f]; });
}

namespace {
const registry::Registrar<fvm::GradientScheme, LeastSquares> registerLeastSquares{
    "leastSquares", "weighted (1/|d|^2) least squares over face neighbours, exact for linear fields",
    LeastSquares::parameters()};
}  // namespace

}  // namespace numels::gradient
