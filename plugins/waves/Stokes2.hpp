#pragma once
// stokes2: Stokes' second-order wave (Dean & Dalrymple, 1991, §11.2), a = H/2,
//   eta = a cos(theta) + (k a^2 / 4) cosh(kh) (2 + cosh(2kh)) / sinh^3(kh) cos(2 theta),
//   u = (airy) + (3/4) a^2 omega k cosh(2k(z+h)) / sinh^4(kh) cos(2 theta),
//   w = (airy) + (3/4) a^2 omega k sinh(2k(z+h)) / sinh^4(kh) sin(2 theta),
//   p_d = (airy) + (3/2) s [cosh(2k(z+h)) / sinh^2(kh) - 1/3] cos(2 theta) - (1/2) s [cosh(2k(z+h)) - 1],
//   s = g k a^2 / sinh(2kh),
// the pressure per unit density; Euler's equation and both surface conditions
// hold to third order in a (tests/unit/waves/WaveTheoryTest.cpp),
// with the linear dispersion relation. The crests are higher and sharper, the
// troughs flatter. In shallow water the second-order term grows as the
// Ursell number H lambda^2 / h^3; past about 26 the theory is no longer valid
// and the wave is refused.
//   "wave": {"type": "stokes2", "height": 0.08, "period": 1.2, "depth": 0.6}
#include "waves/Wave.hpp"

namespace numels::waves {

class Stokes2 : public Wave {
public:
    Stokes2(const WaveContext& context, const Dict& dict);
    static ParamSpec parameters() { return commonParameters(); }

protected:
    double elevationAt(double theta) const override;
    double elevationDerivativeAt(double theta) const override;
    void velocityAt(double theta, double z, double& alongE, double& alongUp) const override;
    double pressureAt(double theta, double z) const override;

private:
    double a_, eta2_;  ///< the amplitude, and the second-order elevation's
};

}  // namespace numels::waves
