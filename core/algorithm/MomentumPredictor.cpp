#include "algorithm/MomentumPredictor.hpp"

#include "fields/ComponentPatchField.hpp"
#include "fvm/ConvectionKernels.hpp"
#include "fvm/ConvectionMatrix.hpp"
#include "fvm/CellGather.hpp"
#include "fvm/FluxSums.hpp"
#include "mesh/PolyMesh.hpp"

#include <algorithm>

namespace numels::algorithm {

std::vector<int> solvedDirections(const mesh::PolyMesh& mesh) {
    Vec3 solve = Vec3::Ones();
    for (const auto& p : mesh.patches())
        if (p.type == mesh::PatchType::empty && p.size > 0) {
            const Vec3 n = mesh.geometry().Sf[p.start].cwiseAbs() / mesh.geometry().magSf[p.start];
            for (int k = 0; k < 3; ++k)
                if (n[k] > 0.9) solve[k] = 0;
        }
    std::vector<int> out;
    for (int k = 0; k < 3; ++k)
        if (solve[k] > 0) out.push_back(k);
    return out;
}

void MomentumPredictor::zeroUnsolved(fields::CellField<Vec3>& U) const {
    for (int k = 0; k < 3; ++k)
        if (std::find(directions_.begin(), directions_.end(), k) == directions_.end())
            for (Index c = 0; c < mesh_.nCells(); ++c) U[c][k] = 0.0;
}

MomentumPredictor::MomentumPredictor(fields::CellField<Vec3>& U, std::unique_ptr<fvm::ConvectionScheme> convection,
                                     const fvm::GradientScheme& gradient, const fvm::Laplacian& laplacian,
                                     std::unique_ptr<linear::LinearSolver> solver, double theta,
                                     std::vector<int> directions, fields::FieldStore& store)
    : U_(U), mesh_(U.mesh()), convection_(std::move(convection)), gradient_(gradient), laplacian_(laplacian),
      solver_(std::move(solver)), theta_(theta), directions_(std::move(directions)) {
    const Index nC = mesh_.nCells();
    const char* names[3] = {"U_x", "U_y", "U_z"};
    for (int k = 0; k < 3; ++k) {
        component_[k] = std::make_unique<fields::CellField<double>>(names[k], mesh_, 0.0);
        fields::attachComponentBoundary(*component_[k], U_, k, store);
        old_[k].assign(nC, 0.0);
        explicitOld_[k].assign(nC, 0.0);
    }
    A_.build(mesh_);
    eq_.resize(nC, mesh_.nInternalFaces());
    beta_.assign(mesh_.nInternalFaces(), 0.0);
    for (auto* v : {&div_, &work_, &x_}) v->assign(nC, 0.0);
    inflow_.assign(mesh_.nFaces() - mesh_.nInternalFaces(), 0.0);
    gradComponent_.assign(nC, Vec3::Zero());
    netMass_.assign(nC, 0.0);
    implicitRate_.assign(nC, 0.0);
}

void MomentumPredictor::syncComponents() {
    for (int k = 0; k < 3; ++k) {
        auto& comp = *component_[k];
        for (Index c = 0; c < mesh_.nCells(); ++c) comp[c] = U_[c][k];
        comp.correctBoundary();
    }
}

void MomentumPredictor::turnOldLevel(const Mat3& Q) {
    for (Index c = 0; c < mesh_.nCells(); ++c)
        for (auto* level : {&old_, &explicitOld_}) {
            const Vec3 v = Q * Vec3((*level)[0][c], (*level)[1][c], (*level)[2][c]);
            for (int k = 0; k < 3; ++k) (*level)[k][c] = v[k];
        }
}

void MomentumPredictor::faceWeights(const fields::CellField<double>& component, std::span<const double> flux,
                                    double deltaT) {
    gradient_.gradientOf(component, gradComponent_);
    convection_->weights({mesh_, component.values(), gradComponent_, flux, deltaT}, beta_);
}

void MomentumPredictor::beginStep(std::span<const double> flux, std::span<const double> nuFace, double deltaT) {
    weightsKept_ = false;
    syncComponents();
    const Index nC = mesh_.nCells();
    for (int k = 0; k < 3; ++k) std::copy(component_[k]->values().begin(), component_[k]->values().end(), old_[k].begin());
    if (theta_ >= 1.0) return;
    const bool convectiveForm = !density_.empty();
    if (convectiveForm) fvm::netOutflow(mesh_, flux, netMass_);
    for (int k : directions_) {
        // (1 - theta) [D(u^n) - C(u^n)] with the flux and boundary values of t^n.
        auto& comp = *component_[k];
        faceWeights(comp, flux, deltaT);
        fvm::boundaryFaceValues(comp, inflow_);
        fvm::convectiveDivergence(mesh_, flux, comp.values(), beta_, inflow_, div_);
        laplacian_.apply(nuFace, comp, gradComponent_, work_);
        for (Index c = 0; c < nC; ++c) explicitOld_[k][c] = (1.0 - theta_) * (work_[c] - div_[c]);
        if (convectiveForm)
            for (Index c = 0; c < nC; ++c) explicitOld_[k][c] += (1.0 - theta_) * old_[k][c] * netMass_[c];
    }
}

void MomentumPredictor::predict(std::span<const double> flux, std::span<const double> nuFace,
                                std::span<const Vec3> pressureAcceleration, double deltaT) {
    const auto& V = mesh_.geometry().V;
    const Index nC = mesh_.nCells();
    const bool convectiveForm = !density_.empty();
    if (convectiveForm) fvm::netOutflow(mesh_, flux, netMass_);
    for (int k : directions_) {
        auto& comp = *component_[k];
        eq_.setZero();
        for (Index c = 0; c < nC; ++c) {
            const double m = convectiveForm ? density_[c] * V[c] : V[c];  // the cell's mass, or volume
            eq_.diag[c] = m / deltaT;
            eq_.source[c] = m / deltaT * old_[k][c] + explicitOld_[k][c] + m * pressureAcceleration[c][k];
        }
        if (!source_.empty())
            for (Index c = 0; c < nC; ++c) eq_.source[c] += source_[c][k];
        if (!relaxRate_.empty())
            for (Index c = 0; c < nC; ++c)
                if (relaxRate_[c] > 0) {
                    const double mr = (convectiveForm ? density_[c] * V[c] : V[c]) * relaxRate_[c];
                    eq_.diag[c] += mr;
                    eq_.source[c] += mr * relaxTarget_[c][k];
                }
        auto& beta = keptBeta_[static_cast<std::size_t>(k)];
        if (!(keepWeights_ && weightsKept_)) {
            faceWeights(comp, flux, deltaT);
            beta.assign(beta_.begin(), beta_.end());
        }
        fvm::addConvection(mesh_, flux, beta, comp, theta_, eq_);
        if (convectiveForm)
            for (Index c = 0; c < nC; ++c) eq_.diag[c] -= theta_ * netMass_[c];
        laplacian_.assemble(nuFace, comp, gradComponent_, eq_, theta_);
        if (k == directions_.front())
            for (Index c = 0; c < nC; ++c) {
                const double m = convectiveForm ? density_[c] * V[c] : V[c];
                implicitRate_[c] = eq_.diag[c] / m - 1.0 / deltaT - (relaxRate_.empty() ? 0.0 : relaxRate_[c]);
            }
        A_.fill(eq_);
        std::copy(comp.values().begin(), comp.values().end(), x_.begin());
        stats_ = solver_->solve(A_, eq_.source, x_);
        for (Index c = 0; c < nC; ++c) U_[c][k] = x_[c];
    }
    weightsKept_ = true;
    U_.correctBoundary();
    syncComponents();
}

void MomentumPredictor::transposeViscousTerm(std::span<const double> muFace, std::span<Vec3> result) {
    const auto& g = mesh_.geometry();
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    const Index nC = mesh_.nCells();
    for (int k = 0; k < 3; ++k) {
        gradAll_[k].resize(nC);
        if (std::find(directions_.begin(), directions_.end(), k) == directions_.end())
            std::fill(gradAll_[k].begin(), gradAll_[k].end(), Vec3::Zero());
        else
            gradient_.gradientOf(*component_[k], gradAll_[k]);
    }
    // (grad u)^T_f . S_f = sum_j S_j grad(u_j)_f times mu_f, outward from the
    // owner, with grad(u_j)_f interpolated inside and the cell's on the boundary.
    std::fill(result.begin(), result.end(), Vec3::Zero());
    const auto faceTerm = [&](Index f, bool internal) -> Vec3 {
        const Vec3& S = g.Sf[f];
        Vec3 t = Vec3::Zero();
        for (int j = 0; j < 3; ++j) {
            const Vec3 gf = internal ? Vec3(g.w[f] * gradAll_[j][own[f]] + (1.0 - g.w[f]) * gradAll_[j][nei[f]])
                                     : gradAll_[j][own[f]];
            t += S[j] * gf;
        }
        t *= muFace[f];
        return t;
    };
    fvm::gatherFaces<fvm::FaceSign::outward>(mesh_, result, [&](Index f) { return faceTerm(f, true); },
        [&](Index f) { return faceTerm(f, false); });
    // Keep the unsolved direction of a 2-D case out.
    for (int k = 0; k < 3; ++k)
        if (std::find(directions_.begin(), directions_.end(), k) == directions_.end())
            for (Index c = 0; c < nC; ++c) result[c][k] = 0.0;
}

}  // namespace numels::algorithm
