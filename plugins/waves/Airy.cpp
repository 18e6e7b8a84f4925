#include "Airy.hpp"

#include "registry/Registrar.hpp"

#include <cmath>

namespace numels::waves {

Airy::Airy(const WaveContext& context, const Dict& dict) : Wave(context, dict) {}

double Airy::elevationAt(double theta) const { return 0.5 * height_ * std::cos(theta); }

double Airy::elevationDerivativeAt(double theta) const { return -0.5 * height_ * std::sin(theta); }

void Airy::velocityAt(double theta, double z, double& alongE, double& alongUp) const {
    const double a = 0.5 * height_;
    alongE = a * omega_ * coshRatio(k_, z, depth_) * std::cos(theta);
    alongUp = a * omega_ * sinhRatio(k_, z, depth_) * std::sin(theta);
}

double Airy::pressureAt(double theta, double z) const {
    // cosh(k(z+h))/cosh(kh) = coshRatio tanh(kh).
    return g_ * 0.5 * height_ * coshRatio(k_, z, depth_) * std::tanh(k_ * depth_) * std::cos(theta);
}

namespace {
const registry::Registrar<Wave, Airy> registerAiry{
    "airy", "linear (Airy) regular wave: height, period or wavelength, depth, direction", Airy::parameters()};
}

}  // namespace numels::waves
