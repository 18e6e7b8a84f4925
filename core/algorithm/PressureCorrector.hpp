#pragma once
// The projection of the fractional step (REFERENCE.md, DESIGN.md §1), on the
// collocated grid with a compact face gradient (no checkerboard):
//   u^ = u* - dt a_p                    the predicted velocity without the old
//                                       pressure acceleration a_p = -grad(p)/rho
//   F^ = interpolate(u^).Sf             inside; on the boundary u^ through the
//                                       velocity's conditions (an outlet's
//                                       zeroGradient sees u^, not u*)
//   div(k_f grad p) = div F^            k_f = dt/rho per face, with the deferred
//                                       non-orthogonal correction
//   F = F^ - k_f snGrad(p) |Sf|         divergence-free to the solver's tolerance
//   u = u^ + dt a_p(p)                  the new cell acceleration from the new p
// The face coefficient k_f is an input, so variable density only changes
// what the mode passes in.
#include "Export.hpp"
#include "fields/CellField.hpp"
#include "fvm/GradientScheme.hpp"
#include "fvm/Laplacian.hpp"
#include "fvm/LduSystem.hpp"
#include "linear/CsrMatrix.hpp"
#include "linear/LinearSolver.hpp"

#include <memory>
#include <vector>

namespace numels::algorithm {

class NUMELS_API PressureCorrector {
public:
    /// `pRefCell`/`pRefValue` pin the level when no boundary fixes p (asked
    /// at every solve: inletOutlet fixes p only where flow enters).
    PressureCorrector(fields::CellField<double>& p, const fvm::GradientScheme& gradient, const fvm::Laplacian& laplacian,
                      std::unique_ptr<linear::LinearSolver> solver, int nNonOrthogonalCorrectors, Index pRefCell,
                      double pRefValue);

    /// -grad(p)/rho per cell (here with one rho; `inverseRho` per cell).
    void pressureAcceleration(double inverseRho, std::span<Vec3> acceleration);
    /// Projects U (holding u*, predicted with `acceleration`) and fills the new
    /// flux; `faceCoefficient` is dt/rho per face, `inverseRho` 1/rho.
    void correct(fields::CellField<Vec3>& U, std::span<const Vec3> acceleration, std::span<const double> faceCoefficient,
                 double inverseRho, double deltaT, std::span<double> flux);

    /// Whether the last solve's boundary conditions fixed the level of p.
    bool pressureFixed() const { return pressureFixed_; }
    const linear::SolveStats& stats() const { return stats_; }
    const linear::SolveStats* statsPointer() const { return &stats_; }

private:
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
    std::vector<double> div_, x_, fluxHat_, lapFlux_;
    std::vector<Vec3> gradP_;
    linear::SolveStats stats_{};
};

}  // namespace numels::algorithm
