#pragma once
// The momentum predictor of the fractional step (REFERENCE.md, DESIGN.md §1):
// per velocity component, theta-implicit convection and diffusion with the
// old-time halves explicit and the latest pressure acceleration as a source,
//   V (u* - u^n)/dt + theta [C(u*) - D(u*)] + (1 - theta) [C(u^n) - D(u^n)] = V a_p,
// C with the face flux F and the face weights of schemes.convection.U, D the
// Laplacian of nu per face with the over-relaxed non-orthogonal correction.
// Inputs per face (F, nu_f) and per cell (a_p = -grad(p)/rho), so two phases
// only change what the mode passes in.
#include "Export.hpp"
#include "fields/CellField.hpp"
#include "fvm/ConvectionScheme.hpp"
#include "fvm/GradientScheme.hpp"
#include "fvm/Laplacian.hpp"
#include "fvm/LduSystem.hpp"
#include "linear/CsrMatrix.hpp"
#include "linear/LinearSolver.hpp"

#include <array>
#include <memory>
#include <vector>

namespace numels::algorithm {

class NUMELS_API MomentumPredictor {
public:
    /// `directions` are the solved components (2-D: the empty one is left out).
    MomentumPredictor(fields::CellField<Vec3>& U, std::unique_ptr<fvm::ConvectionScheme> convection,
                      const fvm::GradientScheme& gradient, const fvm::Laplacian& laplacian,
                      std::unique_ptr<linear::LinearSolver> solver, double theta, std::vector<int> directions,
                      fields::FieldStore& store);

    /// The old-time level and, for theta < 1, the explicit half
    /// (1 - theta)[D(u^n) - C(u^n)] with the old flux and the old boundary values:
    /// call before the boundary conditions move to t + dt.
    void beginStep(std::span<const double> flux, std::span<const double> nuFace, double deltaT);
    /// u* from the latest flux and pressure acceleration; U holds u* afterwards.
    void predict(std::span<const double> flux, std::span<const double> nuFace, std::span<const Vec3> pressureAcceleration,
                 double deltaT);
    /// Copies U into the component fields (after U changed elsewhere).
    void syncComponents();

    const std::vector<int>& directions() const { return directions_; }
    const linear::SolveStats& stats() const { return stats_; }
    const linear::SolveStats* statsPointer() const { return &stats_; }

private:
    void faceWeights(const fields::CellField<double>& component, std::span<const double> flux, double deltaT);

    fields::CellField<Vec3>& U_;
    const mesh::PolyMesh& mesh_;
    std::unique_ptr<fvm::ConvectionScheme> convection_;
    const fvm::GradientScheme& gradient_;
    const fvm::Laplacian& laplacian_;
    std::unique_ptr<linear::LinearSolver> solver_;
    double theta_;
    std::vector<int> directions_;

    std::array<std::unique_ptr<fields::CellField<double>>, 3> component_;
    linear::CsrMatrix A_;
    fvm::LduSystem eq_;
    std::array<std::vector<double>, 3> old_, explicitOld_;
    std::vector<double> beta_, div_, work_, x_, inflow_;
    std::vector<Vec3> gradComponent_;
    linear::SolveStats stats_{};
};

}  // namespace numels::algorithm
