#pragma once
// Keeps alpha in [0, 1] whatever the scheme, as interFoam's MULES does:
// Zalesak's flux-corrected transport with the unit interval as the bounds.
// The step's face flux of alpha G (alpha^(n+1) = alpha^n - dt/V sum G) is
// split into the upwind flux of alpha^n, G_L, which is bounded at a cell
// Courant number up to 1, and the rest A = G - G_L; each face keeps the
// share lambda_f A of the rest that neither of its cells can take past 0 or
// 1. A compressive scheme (CICSAM, HRIC) downwinds a full cell's outflow
// where its donor gradient gives a false upwind value (thin, skewed cells
// beside a hull, snappyHexMesh's polyhedra); there it loses a step's share
// of its compression and stays in bounds. It acts only in a step whose
// unlimited update leaves [0, 1] by more than the tolerance, so bounded
// runs are not changed. The limited flux is still in flux form: alpha is
// conserved to round-off.
//   limiter.limit(alphaOld, fluxOld, fluxNew, inflowOld, inflowNew, theta, dt, 3e-7, alphaFlux);
#include "Export.hpp"
#include "Types.hpp"
#include "parallel/HaloExchange.hpp"

#include <span>
#include <vector>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::algorithm {

class NUMELS_API AlphaFluxLimiter {
public:
    explicit AlphaFluxLimiter(const mesh::PolyMesh& mesh);

    /// Limits `alphaFlux` where the update would leave [-tolerance, 1 +
    /// tolerance]; returns the number of faces whose flux it changed (summed
    /// over the ranks; 0 when the update was in bounds). `inflow*`: alpha on
    /// the boundary faces where the flux enters; `theta`: the step's weight
    /// of the new flux.
    long limit(std::span<const double> alphaOld, std::span<const double> fluxOld, std::span<const double> fluxNew,
               std::span<const double> inflowOld, std::span<const double> inflowNew, double theta, double deltaT,
               double tolerance, std::span<double> alphaFlux);

private:
    const mesh::PolyMesh& mesh_;
    parallel::HaloExchange halo_;
    std::vector<double> low_, div_, alphaLow_, inPlus_, outMinus_, rPlus_, rMinus_;
};

}  // namespace numels::algorithm
