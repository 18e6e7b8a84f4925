#pragma once
// The old face flux carried into the projection (OpenFOAM's ddtCorr, for the
// fractional step). The projection's face flux departs from the interpolated
// cell velocity by D = F - interpolate(u).S, and sets it afresh each step to
// P(p) = -dt/rho (snGrad(p) |S| - interpolate(grad p).S): a term of order
// dt h^2 that makes a steady state depend on dt and the time error first
// order. Part of the old departure is carried into the predicted flux, and
// part of the projection's own departure with the old pressure taken out:
//   F^ = interpolate(u^).S + c_f D^n - b_f P(p^n),
// so that D^(n+1) = c D^n - b P(p^n) + P(p^(n+1)). With x = dt r_f, r the
// rate of the momentum predictor's implicit operator per unit mass (its
// diagonal without the time term, 1/s), c = max(0, 1 - x (1 - b)) makes D
// relax towards D* = P(p) / x, the steady Rhie-Chow term of the momentum
// operator, -(snGrad(p) |S| - interpolate(grad p).S) / (rho r), whatever dt,
// wherever x <= 1. b sets how D follows a D* that changes: the theta-method's
// p^(n+1) is the pressure of t^n + theta dt (Crank-Nicolson: of the midpoint),
// and with
//   b = 1 - (1 - x) / (1 - (1 - theta) x)       (x <= 1/2)
// D^(n+1) lags D*(t^(n+1)) by the time 1/r and nothing that is first order
// in dt, so the time scheme keeps its order. Towards x = 1, b falls linearly
// to 0 (else D would relax ever more slowly); where a step is longer than a
// cell's implicit time 1/r (x > 1) nothing is carried and D is the
// projection's own. D^n and P(p^n) come from the saved flux, velocity and
// pressure, so a restart needs no further state.
#include "Export.hpp"
#include "Types.hpp"
#include "parallel/HaloExchange.hpp"

#include <span>
#include <vector>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::algorithm {

class NUMELS_API OldFluxCorrection {
public:
    /// `theta` is the momentum equation's time weight (1/2 Crank-Nicolson, 1 Euler).
    OldFluxCorrection(const mesh::PolyMesh& mesh, double theta);

    /// D^n on the internal faces from the flux and cell velocity of t^n, and
    /// `projectionDeparture` P(p^n) with this step's dt (PressureCorrector::departure).
    void beginStep(std::span<const double> flux, std::span<const Vec3> U, std::span<const double> projectionDeparture);
    /// c_f D^n - b_f P(p^n) per face into `carried` (zero on boundary faces);
    /// `implicitRate` is r per cell [1/s], current in ghost cells or not (it is exchanged here).
    void carried(std::span<const double> implicitRate, double deltaT, std::span<double> carried);

private:
    const mesh::PolyMesh& mesh_;
    double theta_;
    std::vector<double> departure_, projectionDeparture_, rate_;
    parallel::HaloExchange halo_;
};

}  // namespace numels::algorithm
