#pragma once
// airy: linear (Airy) wave theory, amplitude a = H/2,
//   eta = a cos(theta),
//   u = a omega cosh(k(z+h))/sinh(kh) cos(theta),  w = a omega sinh(k(z+h))/sinh(kh) sin(theta),
//   p_d = rho g a cosh(k(z+h))/cosh(kh) cos(theta).
// Good for small steepness (H/lambda below about 0.01); stokes2 beyond.
//   "wave": {"type": "airy", "height": 0.02, "period": 1.2, "depth": 0.6}
#include "waves/Wave.hpp"

namespace numels::waves {

class Airy : public Wave {
public:
    Airy(const WaveContext& context, const Dict& dict);
    static ParamSpec parameters() { return commonParameters(); }

protected:
    double elevationAt(double theta) const override;
    double elevationDerivativeAt(double theta) const override;
    void velocityAt(double theta, double z, double& alongE, double& alongUp) const override;
    double pressureAt(double theta, double z) const override;
};

}  // namespace numels::waves
