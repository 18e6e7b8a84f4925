#pragma once
// The momentum predictor of the fractional step (REFERENCE.md, DESIGN.md §1):
// per velocity component, theta-implicit convection and diffusion with the
// old-time halves explicit and the latest pressure acceleration as a source,
//   V (u* - u^n)/dt + theta [C(u*) - D(u*)] + (1 - theta) [C(u^n) - D(u^n)] = V a_p,
// C with the face flux F and the face weights of schemes.convection.U, D the
// Laplacian of nu per face with the over-relaxed non-orthogonal correction.
// Inputs per face (F, nu_f) and per cell (a_p = -grad(p)/rho), so two phases
// only change what the mode passes in.
//
// Two phases (setInertia): the equation per volume, with the cell density rho_P,
// the mass flux m_f for F and mu_f for nu_f, in convective form
//     rho_P V (u* - u^n)/dt + theta [C_m(u*) - D(u*)] + (1 - theta) [...]^n = rho_P V a_p + S,
//     C_m(u) = sum_f m_f u_f - u_P sum_f m_f,
// so a uniform velocity stays uniform whatever the density does, and a cell
// of water takes the momentum a face brings in proportion to the mass it
// brings, not to its volume. S is an explicit source (setExplicitSource):
// the div(mu (grad u)^T) of a variable viscosity (transposeViscousTerm).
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

/// Velocity components a mesh solves: all but the direction its empty patches face (2-D).
NUMELS_API std::vector<int> solvedDirections(const mesh::PolyMesh& mesh);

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
    /// The old-time level and explicit half of beginStep() turned by Q, the
    /// rotation from the mesh's axes at t^n to those at t^(n+1): on a mesh
    /// that turns, velocities are in its axes, so the old level is written in
    /// the new ones (exact for any rotation, where a -omega x U source is not).
    void turnOldLevel(const Mat3& Q);

    /// Solve per volume with this cell density [kg/m3] (the span is read at
    /// every step and must outlive the predictor); flux and nuFace are then
    /// the mass flux [kg/s] and mu per face [Pa s].
    void setInertia(std::span<const double> cellDensity) { density_ = cellDensity; }
    /// An explicit force per cell [N], added to every predict (outlives it).
    void setExplicitSource(std::span<const Vec3> source) { source_ = source; }
    /// A relaxation r (u_target - u) per unit mass, implicit: rate r [1/s] and
    /// target per cell (zones, waves/Zones.hpp; the spans outlive the predictor).
    void setRelaxation(std::span<const double> rate, std::span<const Vec3> target) {
        relaxRate_ = rate;
        relaxTarget_ = target;
    }
    /// sum_f mu_f (grad u)^T_f . S_f per cell [N]: the part of the viscous
    /// stress a constant viscosity does not see, from the latest U.
    void transposeViscousTerm(std::span<const double> muFace, std::span<Vec3> result);

    /// Keep the convection scheme's face weights of the step's last predict
    /// (true) or find them anew from the latest U (false, the default): a
    /// coupling iteration that must converge cannot follow the switches of
    /// a bounded scheme, which would keep its iterates apart.
    void keepWeights(bool keep) { keepWeights_ = keep; }

    const std::vector<int>& directions() const { return directions_; }
    /// Sets the unsolved component of a 2-D case exactly to zero in U.
    void zeroUnsolved(fields::CellField<Vec3>& U) const;
    const linear::SolveStats& stats() const { return stats_; }
    const linear::SolveStats* statsPointer() const { return &stats_; }
    /// The last predict's implicit operator per unit mass, per cell [1/s]: the
    /// first solved component's diagonal without the time term, over the
    /// cell's mass (or volume). 1/r is the time a cell's velocity takes to
    /// relax under convection and diffusion alone.
    std::span<const double> implicitRate() const { return implicitRate_; }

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
    std::array<std::vector<double>, 3> keptBeta_;  ///< per component, of the last predict
    bool keepWeights_ = false, weightsKept_ = false;
    std::vector<Vec3> gradComponent_;
    std::array<std::vector<Vec3>, 3> gradAll_;
    std::vector<double> netMass_, implicitRate_;
    std::span<const double> density_;
    std::span<const Vec3> source_;
    std::span<const double> relaxRate_;
    std::span<const Vec3> relaxTarget_;
    linear::SolveStats stats_{};
};

}  // namespace numels::algorithm
