#pragma once
// verticalDamping: the passive wave damping of Choi & Yoon (2009), as
// STAR-CCM+'s VOF wave damping: the vertical velocity w is damped by
//   S = -rho (f1 + f2 |w|) (e^{xi^n} - 1)/(e - 1) w
// (the exponential blending with n = 2), and nothing else: a current or the
// flow past a ship goes through, alpha is left to follow. No target wave is
// needed. Implicit in w, with |w| from the latest velocity.
//   "zones": {"outlet": {"type": "verticalDamping", "from": [12, 0, 0], "to": [16, 0, 0]}}
#include "waves/Zone.hpp"
#include "waves/ZoneExtent.hpp"

namespace numels::waves {

class VerticalDamping : public Zone {
public:
    VerticalDamping(const ZoneContext& context, const Dict& dict);
    static ParamSpec parameters();
    void addVelocityRelaxation(double t, std::span<const Vec3> U, std::span<double> rate,
                               std::span<Vec3> rateTarget) const override;

private:
    const fields::FieldStore& store_;
    ZoneExtent extent_;
    double f1_, f2_;
};

}  // namespace numels::waves
