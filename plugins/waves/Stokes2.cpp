#include "Stokes2.hpp"

#include "registry/Registrar.hpp"

#include <cmath>
#include <string>

namespace numels::waves {

namespace {
// cosh(2k(z+h)) / sinh^4(kh) and sinh(2k(z+h)) / sinh^4(kh) without overflow:
// with q = e^{-2kh}, sinh(kh) = e^{kh}(1 - q)/2, and cosh(2k(z+h)) = (e^{2k(z+h)} + e^{-2k(z+h)})/2.
double secondOrderRatio(double k, double z, double h, double sign) {
    const double q = std::exp(-2 * k * h);
    const double num = std::exp(2 * k * z - 2 * k * h) + sign * std::exp(-2 * k * z - 6 * k * h);
    return 8.0 * num / std::pow(1.0 - q, 4);
}
}  // namespace

Stokes2::Stokes2(const WaveContext& context, const Dict& dict) : Wave(context, dict), a_(0.5 * height_) {
    // cosh(kh) (2 + cosh(2kh)) / sinh^3(kh) = 4 (1 + q) (2q + (1 + q^2)/2) / (1 - q)^3, q = e^{-2kh}.
    const double q = std::exp(-2 * k_ * depth_);
    eta2_ = k_ * a_ * a_ / 4.0 * 4.0 * (1 + q) * (2 * q + 0.5 * (1 + q * q)) / std::pow(1 - q, 3);
    const double ursell = height_ * wavelength_ * wavelength_ / std::pow(depth_, 3);
    if (ursell > 26.0)
        dict.fail("Ursell number H lambda^2 / h^3 = " + std::to_string(ursell) +
                  " is past 26: second-order Stokes theory does not hold in water this shallow (a cnoidal wave would)");
}

double Stokes2::elevationAt(double theta) const { return a_ * std::cos(theta) + eta2_ * std::cos(2 * theta); }

double Stokes2::elevationDerivativeAt(double theta) const {
    return -a_ * std::sin(theta) - 2 * eta2_ * std::sin(2 * theta);
}

void Stokes2::velocityAt(double theta, double z, double& alongE, double& alongUp) const {
    const double second = 0.75 * a_ * a_ * omega_ * k_;
    alongE = a_ * omega_ * coshRatio(k_, z, depth_) * std::cos(theta) +
             second * secondOrderRatio(k_, z, depth_, +1) * std::cos(2 * theta);
    alongUp = a_ * omega_ * sinhRatio(k_, z, depth_) * std::sin(theta) +
              second * secondOrderRatio(k_, z, depth_, -1) * std::sin(2 * theta);
}

double Stokes2::pressureAt(double theta, double z) const {
    // With q = e^{-2kh} and c = e^{2kz} (1 + e^{-4k(z+h)}) / 2 = cosh(2k(z+h)) e^{-2kh}:
    // cosh(2k(z+h)) / sinh^2(kh) = 4c / (1 - q)^2, and g k a^2 / sinh(2kh) = 2 g k a^2 q / (1 - q^2).
    const double q = std::exp(-2 * k_ * depth_);
    const double c = 0.5 * std::exp(2 * k_ * z) * (1 + std::exp(-4 * k_ * (z + depth_)));
    const double gka2 = g_ * k_ * a_ * a_;
    const double s = 2 * gka2 * q / (1 - q * q);  // g k a^2 / sinh(2kh)
    const double sc2 = 2 * gka2 * c / (1 - q * q);  // g k a^2 cosh(2k(z+h)) / sinh(2kh)
    return g_ * a_ * coshRatio(k_, z, depth_) * std::tanh(k_ * depth_) * std::cos(theta) +
           1.5 * s * (4 * c / ((1 - q) * (1 - q)) - 1.0 / 3.0) * std::cos(2 * theta) - 0.5 * (sc2 - s);
}

namespace {
const registry::Registrar<Wave, Stokes2> registerStokes2{
    "stokes2", "second-order Stokes regular wave: height, period or wavelength, depth, direction",
    Stokes2::parameters()};
}

}  // namespace numels::waves
