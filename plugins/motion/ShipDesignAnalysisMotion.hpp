#pragma once
// motion `SDA`: OpenFOAM's "ship design analysis" motion of a tank on a ship
// (solidBodyMotionFunctions::SDA, the sloshingTank tutorials), so that a
// tank OpenFOAM users know runs unchanged. About the centre CofG (mesh
// coordinates) a roll about x, a sway along y and a heave along z share one
// phase, whose period sweeps linearly in time:
//     T(t) = Tp + dTp t / dTi,   w = 2 pi / T(t)
//     phi(t) = 2 pi ((Tp / T - 1) + ln(T / Tp)) / r,   r = dTp / dTi
//     roll  = A(t) sin(w t + phi),  A(t) = max(rollAmax exp(-(T - Tpn)^2 / (2 Q)), rollAmin)  [rad]
//     sway  = swayA  (sin(w t + phi + pi)   - sin(phi + pi))
//     heave = heaveA (sin(w t + phi + pi/2) - sin(phi + pi/2))
// With lambda > 1 the model is at scale 1:lambda: lengths divided by lambda,
// times by sqrt(lambda). Velocities are the derivatives of these,
// central differences over 1e-6 of the period (1e-12 relative).
//   "motion": {"type": "SDA", "CofG": [0, 0, 0], "lambda": 50, "rollAmax": 0.22654, "rollAmin": 0.10472,
//              "heaveA": 3.79, "swayA": 2.34, "Q": 2, "Tp": 13.93, "Tpn": 11.93, "dTi": 0.059, "dTp": -0.001}
#include "motion/MeshMotion.hpp"

namespace numels::motion {

class ShipDesignAnalysisMotion : public MeshMotion {
public:
    ShipDesignAnalysisMotion(const MeshMotionContext& context, const Dict& dict);
    static ParamSpec parameters();
    MeshPlacement at(double t) const override;
    /// Roll [rad], sway and heave [m] at time t.
    Vec3 rollSwayHeave(double t) const;

private:
    Vec3 centre_;
    double rollAmax_, rollAmin_, heaveA_, swayA_, Q_, Tp_, Tpn_, dTi_, dTp_;
};

}  // namespace numels::motion
