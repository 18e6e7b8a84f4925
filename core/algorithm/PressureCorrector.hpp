#pragma once
// The projection of the fractional step (REFERENCE.md, DESIGN.md §1), on the
// collocated grid with a compact face gradient (no checkerboard):
//   u^ = u* - dt a_p                    the predicted velocity without the old
//                                       pressure acceleration a_p = -grad(p)/rho
//   F^ = interpolate(u^).Sf [+ carried]  inside; on the boundary u^ through the
//                                       velocity's conditions (an outlet's
//                                       zeroGradient sees u^, not u*)
//   div(k_f grad p) = div F^            k_f = dt/rho per face, with the deferred
//                                       non-orthogonal correction
//   F = F^ - k_f snGrad(p) |Sf|         divergence-free to the solver's tolerance
//   u = u^ + dt a_p(p)                  the new cell acceleration from the new p
// The face coefficient k_f is an input, so variable density only changes
// what the mode passes in.
//
// Balanced force (two phases, p_rgh = p - rho gh): pressure and gravity act
// on faces, as one face force per volume f_f = -snGrad(p_rgh) - gh_f snGrad(rho),
// and the cells take their acceleration from the faces (FaceReconstruction):
//   a_P = reconstruct(f_f |S_f| / rho_f)           (faceAcceleration)
//   F^  = interpolate(u^).Sf - k_f G_f,            G_f = gh_f snGrad(rho) |S_f|
//   div(k_f grad p_rgh) = div F^,  F = F^ - k_f snGrad(p_rgh) |S_f|
//   u   = u^ + dt a_P(p_rgh)
// Still water is then a discrete solution (u = 0) whatever the density
// ratio: the face forces cancel face by face and the cells see their sum.
#include "Export.hpp"
#include "fields/CellField.hpp"
#include "fvm/FaceReconstruction.hpp"
#include "fvm/GradientScheme.hpp"
#include "fvm/Laplacian.hpp"
#include "fvm/LduSystem.hpp"
#include "linear/CsrMatrix.hpp"
#include "linear/LinearSolver.hpp"
#include "parallel/HaloExchange.hpp"

#include <memory>
#include <vector>

namespace numels::algorithm {

class NUMELS_API PressureCorrector {
public:
    /// `pRefCell`/`pRefValue` pin the level when no boundary fixes p (asked
    /// at every solve: inletOutlet fixes p only where flow enters); pRefCell
    /// is a local cell, -1 on the ranks of a distributed run that do not own it.
    /// The accelerations and velocities it gives are current in ghost cells.
    PressureCorrector(fields::CellField<double>& p, const fvm::GradientScheme& gradient, const fvm::Laplacian& laplacian,
                      std::unique_ptr<linear::LinearSolver> solver, int nNonOrthogonalCorrectors, Index pRefCell,
                      double pRefValue);

    /// -grad(p)/rho per cell (here with one rho; `inverseRho` per cell).
    void pressureAcceleration(double inverseRho, std::span<Vec3> acceleration);
    /// Projects U (holding u*, predicted with `acceleration`) and fills the new
    /// flux; `faceCoefficient` is dt/rho per face, `inverseRho` 1/rho.
    void correct(fields::CellField<Vec3>& U, std::span<const Vec3> acceleration, std::span<const double> faceCoefficient,
                 double inverseRho, double deltaT, std::span<double> flux);

    /// The balanced-force variant: the cell acceleration from the face forces
    /// (-snGrad(p) |S| - bodyForce) / rho_f; `inverseRhoFace` 1/rho_f,
    /// `bodyForce` G_f [N/m3 * m2] per face.
    void faceAcceleration(std::span<const double> inverseRhoFace, std::span<const double> bodyForce,
                          const fvm::FaceReconstruction& reconstruction, std::span<Vec3> acceleration);
    /// Projects U as correct() does, with the body force on the faces and the
    /// cell velocity from the face accelerations (faceCoefficient = dt/rho_f).
    void correctBalanced(fields::CellField<Vec3>& U, std::span<const Vec3> acceleration,
                         std::span<const double> faceCoefficient, std::span<const double> inverseRhoFace,
                         std::span<const double> bodyForce, const fvm::FaceReconstruction& reconstruction,
                         double deltaT, std::span<double> flux);

    /// Makes `flux` divergence-free with the least change of potential form:
    /// -div(grad phi) = -div F, F -= snGrad(phi) |S|, phi = 0 where p fixes
    /// its value and of zero gradient elsewhere (OpenFOAM's correctPhi). At
    /// the start of a run whose walls already move in fluid at rest, the
    /// flux of the initial velocity does not match the walls'; without this
    /// the first step's old flux carries that mismatch into alpha. `store`
    /// holds what phi's conditions read.
    void projectFlux(const fields::FieldStore& store, std::span<double> flux);

    /// A flux per face added to the predicted flux F^ of every projection
    /// (the carried old flux, OldFluxCorrection); the span outlives this.
    void setCarriedFlux(std::span<const double> carried) { carried_ = carried; }
    /// The departure of the flux a projection with the current p gives from
    /// the interpolated velocity it gives, -(k snGrad(p) |S| - interpolate(k grad p).S)
    /// per internal face (k = `faceCoefficient`, dt/rho), into `departure`.
    void departure(std::span<const double> faceCoefficient, std::span<double> departure);
    /// The value pRefCell is pinned to when no boundary fixes the level.
    void setReferenceValue(double value) { pRefValue_ = value; }
    /// Whether the last solve's boundary conditions fixed the level of p.
    bool pressureFixed() const { return pressureFixed_; }
    const linear::SolveStats& stats() const { return stats_; }
    const linear::SolveStats* statsPointer() const { return &stats_; }

private:
    /// u^ = u* - dt a, and its face flux into fluxHat_.
    void predictedFlux(fields::CellField<Vec3>& U, std::span<const Vec3> acceleration, double deltaT);
    /// Solves -div(k grad p) = -div(fluxHat_), then the corrected flux.
    void solve(std::span<const double> faceCoefficient, std::span<double> flux);

    fields::CellField<double>& p_;
    const mesh::PolyMesh& mesh_;
    const fvm::GradientScheme& gradient_;
    const fvm::Laplacian& laplacian_;
    std::unique_ptr<linear::LinearSolver> solver_;
    int nNonOrth_;
    Index pRefCell_;
    double pRefValue_;
    bool pressureFixed_ = false;

    linear::CsrMatrix A_;  ///< kept apart from momentum's: it rarely changes, so a factorisation is reused
    fvm::LduSystem eq_;
    std::vector<double> div_, x_, fluxHat_, lapFlux_, faceForce_, ones_;
    std::vector<Vec3> gradP_, accelerationNew_;
    std::span<const double> carried_;
    linear::SolveStats stats_{};
    parallel::HaloExchange halo_;
};

}  // namespace numels::algorithm
