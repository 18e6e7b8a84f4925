#pragma once
// The volume-fraction equation (REFERENCE.md eq. 1): alpha carried by a face
// flux F relative to the grid,
//     d/dt int alpha dV + sum_f F_f alpha_f = 0,
// alpha_f from a vof scheme (CICSAM, HRIC) or a bounded convection scheme,
// the theta-method in time (forwardEuler theta = 0, Euler 1, CrankNicolson 1/2):
//     V (alpha' - alpha) / dt + theta D(alpha', F') + (1 - theta) D(alpha, F) = 0.
// The implicit part is iterated: each iteration re-evaluates the scheme's
// weights and corrects alpha with the frozen-weight Jacobian (symmetric
// Gauss-Seidel sweeps). The corrections are Anderson-mixed (AndersonMixing.hpp)
// and the first iterate is Crank-Nicolson's explicit step (its half is summed
// anyway). The iterations stop at a global residual below `tolerance` once no
// cell they still move is out of [0, 1] by more than `boundTolerance`.
// Plainly iterated from alpha^n, the weights' switches kept the convergence
// linear: 4.6 iterations a step, up to 50, on the 128^2 oblique step, where
// the mixed ones take 2.0, up to 6. The step ends in flux form with the face flux of
// alpha, theta F' alpha_f' + (1 - theta) F alpha_f, which is the equation's
// output besides alpha: a two-phase momentum equation builds its mass flux
// from it, so alpha is conserved to round-off however far the iterations went.
//   "solvers": {"alpha": {"tolerance": 1e-6, "boundTolerance": 3e-7, "maxIterations": 50, "sweeps": 2,
//                         "andersonHistory": 3, "initialGuess": "explicitStep"}}
#include "Export.hpp"
#include "dictionary/ParamSpec.hpp"
#include "fields/CellField.hpp"
#include "fvm/ConvectionKernels.hpp"
#include "fvm/FaceInterpolation.hpp"
#include "algorithm/AlphaFluxLimiter.hpp"
#include "linear/AndersonMixing.hpp"
#include "linear/LinearSolver.hpp"
#include "parallel/HaloExchange.hpp"

#include <memory>
#include <vector>

namespace numels::algorithm {

/// alpha's face interpolation by name: a vof scheme (CICSAM, HRIC) or a
/// (bounded) convection scheme; a misspelt name lists both families.
NUMELS_API std::unique_ptr<fvm::FaceInterpolation> makeAlphaScheme(const mesh::PolyMesh& mesh, const Dict& d);

class NUMELS_API AlphaEquation {
public:
    /// `settings` is the validated solvers.alpha section (parameters()).
    AlphaEquation(fields::CellField<double>& alpha, std::unique_ptr<fvm::FaceInterpolation> scheme, double theta,
                  const Dict& settings);
    /// `weightUpdates` is the default of the key of that name.
    static ParamSpec parameters(int weightUpdates = 50);

    /// The explicit half with the flux and boundary values of t^n: call before
    /// the boundary conditions move to t + dt.
    void beginStep(std::span<const double> fluxOld, double deltaT);
    /// alpha at t + dt with the new flux (boundary conditions already at t + dt).
    void solve(std::span<const double> fluxNew, double deltaT);

    /// alpha's face value on every face from the current alpha and `flux`,
    /// with the scheme's weights (CICSAM's bounded downwinding; the inflow
    /// value or the cell's on the boundary): the face fraction the next
    /// transport would use, for a mass flux consistent with it.
    void faceFraction(std::span<const double> flux, double deltaT, std::span<double> fraction);
    /// The face flux of alpha of the last step [m3/s].
    std::span<const double> alphaFlux() const { return alphaFlux_; }
    int iterations() const { return iterations_; }
    /// The last solve as a linear solve's statistics (for the run's warnings
    /// about unconverged solves and the residuals function object).
    const linear::SolveStats* statsPointer() const { return &stats_; }
    double residual() const { return residual_; }
    double theta() const { return theta_; }
    /// Faces whose alpha flux the bounding limiter changed in the last step (0: none).
    long limitedFaces() const { return limitedFaces_; }

    /// Wall time of the gradients and the scheme's weights, and of the rest [s].
    double interpolationSeconds() const { return interpolationSeconds_; }
    double updateSeconds() const { return updateSeconds_; }

private:
    void faceWeights(std::span<const double> phi, std::span<const double> flux, std::span<const double> inflow,
                     double deltaT);
    void boundaryInflow(std::span<double> inflow) const;
    /// The first iterate of the implicit part: alpha^n, or the explicit step with the old weights.
    void initialIterate(double deltaT);
    /// The largest amount by which the residual left and the last iteration's
    /// move take a cell's alpha out of [0, 1].
    double unresolvedExcursion(double deltaT) const;

    fields::CellField<double>& alpha_;
    const mesh::PolyMesh& mesh_;
    std::unique_ptr<fvm::FaceInterpolation> scheme_;
    double theta_, tolerance_, boundTolerance_;
    int maxIterations_, sweeps_, weightUpdates_;
    bool explicitGuess_;
    bool limiter_;

    // Work arrays, sized once.
    std::vector<double> alphaOld_, faceFluxOld_, divOld_, divNew_, residualCells_, delta_, alphaIter_, beta_;
    std::vector<double> lastStep_;  ///< how far the last iteration moved each cell's alpha
    std::vector<double> inflowOld_, inflow_, boundary_, alphaFlux_, div_, fluxOld_;
    std::vector<Vec3> grad_;
    fvm::ConvectionOperator jacobian_;
    parallel::HaloExchange halo_;
    linear::AndersonMixing mixing_;
    AlphaFluxLimiter fluxLimiter_;
    long limitedFaces_ = 0;
    int iterations_ = 0;
    double residual_ = 0;
    linear::SolveStats stats_{};
    double interpolationSeconds_ = 0, updateSeconds_ = 0;
};

}  // namespace numels::algorithm
