#include "waves/Dispersion.hpp"

#include <cmath>
#include <stdexcept>

namespace numels::waves {

double angularFrequency(double k, double depth, double g) { return std::sqrt(g * k * std::tanh(k * depth)); }

double wavenumber(double omega, double depth, double g) {
    if (!(omega > 0) || !(depth > 0) || !(g > 0)) throw std::invalid_argument("wavenumber: omega, depth and g must be > 0");
    // Fenton & McKee (1990): k h ~ (omega^2 h/g) coth((omega sqrt(h/g))^1.5)^(2/3), within 1.5 %.
    const double kDeep = omega * omega / g;
    const double s = std::pow(omega * std::sqrt(depth / g), 1.5);
    double k = kDeep / std::pow(std::tanh(s), 2.0 / 3.0);
    // f(k) = g k tanh(kh) - omega^2, f' = g tanh(kh) + g k h (1 - tanh^2).
    for (int i = 0; i < 50; ++i) {
        const double t = std::tanh(k * depth);
        const double f = g * k * t - omega * omega;
        const double df = g * t + g * k * depth * (1.0 - t * t);
        const double step = f / df;
        k -= step;
        if (std::abs(step) <= 1e-15 * k) break;
    }
    return k;
}

}  // namespace numels::waves
