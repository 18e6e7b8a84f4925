#include "algorithm/MomentumPredictor.hpp"

#include "fields/ComponentPatchField.hpp"
#include "fvm/ConvectionKernels.hpp"
#include "fvm/ConvectionMatrix.hpp"
#include "mesh/PolyMesh.hpp"

#include <algorithm>

namespace numels::algorithm {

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
}

void MomentumPredictor::syncComponents() {
    for (int k = 0; k < 3; ++k) {
        auto& comp = *component_[k];
        for (Index c = 0; c < mesh_.nCells(); ++c) comp[c] = U_[c][k];
        comp.correctBoundary();
    }
}

void MomentumPredictor::faceWeights(const fields::CellField<double>& component, std::span<const double> flux,
                                    double deltaT) {
    gradient_.gradientOf(component, gradComponent_);
    convection_->weights({mesh_, component.values(), gradComponent_, flux, deltaT}, beta_);
}

void MomentumPredictor::beginStep(std::span<const double> flux, std::span<const double> nuFace, double deltaT) {
    syncComponents();
    const Index nC = mesh_.nCells();
    for (int k = 0; k < 3; ++k) std::copy(component_[k]->values().begin(), component_[k]->values().end(), old_[k].begin());
    if (theta_ >= 1.0) return;
    for (int k : directions_) {
        // (1 - theta) [D(u^n) - C(u^n)] with the flux and boundary values of t^n.
        auto& comp = *component_[k];
        faceWeights(comp, flux, deltaT);
        fvm::boundaryFaceValues(comp, inflow_);
        fvm::convectiveDivergence(mesh_, flux, comp.values(), beta_, inflow_, div_);
        laplacian_.apply(nuFace, comp, gradComponent_, work_);
        for (Index c = 0; c < nC; ++c) explicitOld_[k][c] = (1.0 - theta_) * (work_[c] - div_[c]);
    }
}

void MomentumPredictor::predict(std::span<const double> flux, std::span<const double> nuFace,
                                std::span<const Vec3> pressureAcceleration, double deltaT) {
    const auto& V = mesh_.geometry().V;
    const Index nC = mesh_.nCells();
    for (int k : directions_) {
        auto& comp = *component_[k];
        eq_.setZero();
        for (Index c = 0; c < nC; ++c) {
            eq_.diag[c] = V[c] / deltaT;
            eq_.source[c] = V[c] / deltaT * old_[k][c] + explicitOld_[k][c] + V[c] * pressureAcceleration[c][k];
        }
        faceWeights(comp, flux, deltaT);
        fvm::addConvection(mesh_, flux, beta_, comp, theta_, eq_);
        laplacian_.assemble(nuFace, comp, gradComponent_, eq_, theta_);
        A_.fill(eq_);
        std::copy(comp.values().begin(), comp.values().end(), x_.begin());
        stats_ = solver_->solve(A_, eq_.source, x_);
        for (Index c = 0; c < nC; ++c) U_[c][k] = x_[c];
    }
    U_.correctBoundary();
    syncComponents();
}

}  // namespace numels::algorithm
