#include "algorithm/PressureCorrector.hpp"

#include "fields/BoundaryBuilder.hpp"
#include "fvm/FluxSums.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/ThreadReduce.hpp"

#include <algorithm>
#include <cmath>

namespace numels::algorithm {

namespace {

// True when the boundary conditions fix the level of p: the matrix then has
// boundary contributions on its diagonal beyond the internal faces' (each
// internal face adds |upper| to two diagonals). Asked per solve, as a
// condition such as inletOutlet fixes p only on faces where flow enters.
// On a distributed mesh the sums run over the owned rows of every rank.
bool boundaryFixesLevel(const mesh::PolyMesh& mesh, const fvm::LduSystem& eq) {
    const Index nOwned = mesh.nOwnedCells();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    double sums[2] = {
        parallel::sum(nOwned, [&](Index c) { return std::abs(eq.diag[c]); }),
        parallel::sum(static_cast<Index>(eq.upper.size()), [&](Index f) {
            return (own[f] < nOwned ? std::abs(eq.upper[f]) : 0.0) + (nei[f] < nOwned ? std::abs(eq.lower[f]) : 0.0);
        })};
    mesh.communicator().sum(sums);
    const double diag = sums[0], offDiagonal = sums[1];
    // The margin is far above the round-off of the two sums (about N eps) and far
    // below one fixed face's share of the diagonal (about 1/(6 N)).
    return diag - offDiagonal > 1e-9 * diag;
}

}  // namespace

PressureCorrector::PressureCorrector(fields::CellField<double>& p, const fvm::GradientScheme& gradient,
                                     const fvm::Laplacian& laplacian, std::unique_ptr<linear::LinearSolver> solver,
                                     int nNonOrthogonalCorrectors, Index pRefCell, double pRefValue)
    : p_(p), mesh_(p.mesh()), gradient_(gradient), laplacian_(laplacian), solver_(std::move(solver)),
      nNonOrth_(nNonOrthogonalCorrectors), pRefCell_(pRefCell), pRefValue_(pRefValue), halo_(mesh_) {
    const Index nC = mesh_.nCells(), nF = mesh_.nFaces();
    A_.build(mesh_);
    eq_.resize(nC, mesh_.nInternalFaces());
    div_.assign(nC, 0.0);
    x_.assign(nC, 0.0);
    fluxHat_.assign(nF, 0.0);
    lapFlux_.assign(nF, 0.0);
    gradP_.assign(nC, Vec3::Zero());
    ones_.assign(nF, 1.0);
    faceForce_.assign(nF, 0.0);
    accelerationNew_.assign(nC, Vec3::Zero());
}

void PressureCorrector::pressureAcceleration(double inverseRho, std::span<Vec3> acceleration) {
    gradient_.gradientOf(p_, acceleration);
    for (auto& a : acceleration) a *= -inverseRho;
    halo_.update(acceleration);
}

void PressureCorrector::predictedFlux(fields::CellField<Vec3>& U, std::span<const Vec3> acceleration,
                                      double deltaT) {
    const auto& g = mesh_.geometry();
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    const Index nC = mesh_.nCells(), nInternal = mesh_.nInternalFaces(), nF = mesh_.nFaces();
    // u^ = u* - dt a_p, on the boundary through U's conditions.
    parallel::forEach(nC, [&](Index c) { U[c] -= deltaT * acceleration[c]; });
    U.correctBoundary();
    parallel::forEach(nInternal, [&](Index f) {
        fluxHat_[f] = (g.w[f] * U[own[f]] + (1.0 - g.w[f]) * U[nei[f]]).dot(g.Sf[f]);
    });
    for (Index f = nInternal; f < nF; ++f) fluxHat_[f] = U.boundaryFaceValue(f).dot(g.Sf[f]);
    if (!carried_.empty()) parallel::forEach(nF, [&](Index f) { fluxHat_[f] += carried_[f]; });
}

void PressureCorrector::solve(std::span<const double> faceCoefficient, std::span<double> flux) {
    const Index nC = mesh_.nCells(), nF = mesh_.nFaces();
    fvm::netOutflow(mesh_, fluxHat_, div_);
    // -div(k grad p) = -div F^, with the deferred non-orthogonal correction.
    gradient_.gradientOf(p_, gradP_);
    for (int corr = 0; corr <= nNonOrth_; ++corr) {
        eq_.setZero();
        laplacian_.assemble(faceCoefficient, p_, gradP_, eq_);
        parallel::forEach(nC, [&](Index c) { eq_.source[c] -= div_[c]; });
        pressureFixed_ = boundaryFixesLevel(mesh_, eq_);
        if (!pressureFixed_ && pRefCell_ >= 0) {
            // OpenFOAM's setReference: the matrix of a closed domain is singular.
            eq_.source[pRefCell_] += eq_.diag[pRefCell_] * pRefValue_;
            eq_.diag[pRefCell_] += eq_.diag[pRefCell_];
        }
        A_.fill(eq_);
        std::copy(p_.values().begin(), p_.values().end(), x_.begin());
        stats_ = solver_->solve(A_, eq_.source, x_);
        std::copy(x_.begin(), x_.end(), p_.values().begin());
        p_.correctBoundary();
        if (corr < nNonOrth_) gradient_.gradientOf(p_, gradP_);
    }
    // The flux the pressure equation made divergence-free: same coefficients and correction.
    laplacian_.faceFlux(faceCoefficient, p_, gradP_, lapFlux_);
    parallel::forEach(nF, [&](Index f) { flux[f] = fluxHat_[f] - lapFlux_[f]; });
}

void PressureCorrector::projectFlux(const fields::FieldStore& store, std::span<double> flux) {
    // phi's conditions: p's kinds, with homogeneous values.
    nlohmann::json conditions = nlohmann::json::object();
    bool fixed = false;
    for (Index patch = 0; patch < static_cast<Index>(mesh_.patches().size()); ++patch) {
        const auto type = mesh_.patches()[patch].type;
        if (type != mesh::PatchType::patch && type != mesh::PatchType::wall) continue;  // empty, symmetry: their own
        const bool fixes = p_.boundary(patch).fixesValue();
        fixed = fixed || fixes;
        conditions[mesh_.patches()[patch].name]["pcorr"] =
            fixes ? nlohmann::json{{"type", "fixedValue"}, {"value", 0}} : nlohmann::json("zeroGradient");
    }
    fields::CellField<double> phi("pcorr", mesh_, 0.0);
    fields::buildBoundary(phi, Dict::fromJson(conditions, "(the start-up projection)"), store);
    phi.correctBoundary();

    fvm::netOutflow(mesh_, flux, div_);
    eq_.setZero();
    laplacian_.assembleImplicit(ones_, phi, eq_);
    parallel::forEach(mesh_.nCells(), [&](Index c) { eq_.source[c] -= div_[c]; });
    if (!fixed && pRefCell_ >= 0) eq_.diag[pRefCell_] += eq_.diag[pRefCell_];  // phi = 0 there
    A_.fill(eq_);
    std::fill(x_.begin(), x_.end(), 0.0);
    solver_->solve(A_, eq_.source, x_);
    std::copy(x_.begin(), x_.end(), phi.values().begin());
    halo_.update(phi.values());
    phi.correctBoundary();
    gradient_.gradientOf(phi, gradP_);
    laplacian_.faceFlux(ones_, phi, gradP_, lapFlux_);
    parallel::forEach(mesh_.nFaces(), [&](Index f) { flux[f] -= lapFlux_[f]; });
}

void PressureCorrector::correct(fields::CellField<Vec3>& U, std::span<const Vec3> acceleration,
                                std::span<const double> faceCoefficient, double inverseRho, double deltaT,
                                std::span<double> flux) {
    predictedFlux(U, acceleration, deltaT);
    solve(faceCoefficient, flux);
    // u = u^ - dt/rho grad(p).
    gradient_.gradientOf(p_, gradP_);
    parallel::forEach(mesh_.nCells(), [&](Index c) { U[c] -= deltaT * inverseRho * gradP_[c]; });
    halo_.update(U.values());  // the second ghost layer's gradient is not its owner's
    U.correctBoundary();
}

void PressureCorrector::departure(std::span<const double> faceCoefficient, std::span<double> departure) {
    const auto& g = mesh_.geometry();
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    gradient_.gradientOf(p_, gradP_);
    laplacian_.faceFlux(faceCoefficient, p_, gradP_, lapFlux_);
    parallel::forEach(mesh_.nInternalFaces(), [&](Index f) {
        const Vec3 gradFace = g.w[f] * gradP_[own[f]] + (1.0 - g.w[f]) * gradP_[nei[f]];
        departure[f] = -(lapFlux_[f] - faceCoefficient[f] * gradFace.dot(g.Sf[f]));
    });
}

void PressureCorrector::faceAcceleration(std::span<const double> inverseRhoFace, std::span<const double> bodyForce,
                                         const fvm::FaceReconstruction& reconstruction,
                                         std::span<Vec3> acceleration) {
    // snGrad(p) |S| with the Laplacian's own face gradient (and correction).
    gradient_.gradientOf(p_, gradP_);
    laplacian_.faceFlux(ones_, p_, gradP_, lapFlux_);
    parallel::forEach(mesh_.nFaces(), [&](Index f) {
        faceForce_[f] = -(lapFlux_[f] + bodyForce[f]) * inverseRhoFace[f];
    });
    reconstruction.reconstruct(faceForce_, acceleration);
    halo_.update(acceleration);
}

void PressureCorrector::correctBalanced(fields::CellField<Vec3>& U, std::span<const Vec3> acceleration,
                                        std::span<const double> faceCoefficient,
                                        std::span<const double> inverseRhoFace, std::span<const double> bodyForce,
                                        const fvm::FaceReconstruction& reconstruction, double deltaT,
                                        std::span<double> flux) {
    predictedFlux(U, acceleration, deltaT);
    // Gravity enters as a face flux, where the pressure that holds it acts.
    parallel::forEach(mesh_.nFaces(), [&](Index f) { fluxHat_[f] -= faceCoefficient[f] * bodyForce[f]; });
    solve(faceCoefficient, flux);
    // u = u^ + dt a_P(p), the new acceleration from the same face forces.
    faceAcceleration(inverseRhoFace, bodyForce, reconstruction, accelerationNew_);
    parallel::forEach(mesh_.nCells(), [&](Index c) { U[c] += deltaT * accelerationNew_[c]; });
    U.correctBoundary();
}

}  // namespace numels::algorithm
