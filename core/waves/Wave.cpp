#include "waves/Wave.hpp"

#include "registry/RegistryImpl.hpp"
#include "waves/Dispersion.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

template class numels::registry::Registry<numels::waves::Wave>;

namespace numels::waves {

namespace {
// Created at load time so that `numels list` shows the family even when empty.
[[maybe_unused]] const auto& announced = registry::Registry<Wave>::instance();

std::string number(double x) {
    std::ostringstream s;
    s.precision(6);
    s << x;
    return s.str();
}
}  // namespace

ParamSpec Wave::commonParameters() {
    ParamSpec s;
    s.required("height", ParamType::number, "m", "wave height H, crest to trough (twice the amplitude of a linear wave)")
        .optional("period", ParamType::number, "s", "period T (or give the wavelength)")
        .optional("wavelength", ParamType::number, "m", "wavelength (or give the period)")
        .required("depth", ParamType::number, "m", "still-water depth h")
        .optional("direction", ParamType::vector, nlohmann::json::array({1, 0, 0}), "",
                  "direction of travel, inertial; its vertical part is dropped")
        .optional("phase", ParamType::number, 0.0, "deg", "phase at the inertial origin at t = 0 (0: a crest)")
        .optional("ramp", ParamType::number, "s", "time over which the wave grows from rest (default: one period)");
    return s;
}

Wave::Wave(const WaveContext& context, const Dict& dict)
    : height_(dict.get<double>("height")), depth_(dict.get<double>("depth")), g_(context.gravity.norm()),
      phase_(dict.get<double>("phase") * std::numbers::pi / 180.0), level_(context.stillWaterLevel) {
    if (!(g_ > 0)) dict.fail("a wave needs gravity");
    if (!(height_ > 0)) dict.fail("expected a wave height > 0 [m]", "height");
    if (!(depth_ > 0)) dict.fail("expected a depth > 0 [m]", "depth");
    up_ = -context.gravity / g_;
    const Vec3 given = dict.get<Vec3>("direction");
    direction_ = given - given.dot(up_) * up_;
    if (direction_.norm() < 1e-9 * std::max(1.0, given.norm()))
        dict.fail("the direction of travel must have a horizontal part (gravity is along it)", "direction");
    direction_.normalize();

    const bool hasPeriod = dict.has("period"), hasWavelength = dict.has("wavelength");
    if (!hasPeriod && !hasWavelength) dict.fail("give the period or the wavelength");
    if (hasPeriod) {
        period_ = dict.get<double>("period");
        if (!(period_ > 0)) dict.fail("expected a period > 0 [s]", "period");
        omega_ = 2 * std::numbers::pi / period_;
        k_ = waves::wavenumber(omega_, depth_, g_);
    }
    if (hasWavelength) {
        const double lambda = dict.get<double>("wavelength");
        if (!(lambda > 0)) dict.fail("expected a wavelength > 0 [m]", "wavelength");
        const double k = 2 * std::numbers::pi / lambda;
        if (hasPeriod && std::abs(k - k_) > 1e-3 * k_)
            dict.fail("period " + number(period_) + " s and wavelength " + number(lambda) +
                          " m contradict the dispersion relation omega^2 = g k tanh(k h): on depth " +
                          number(depth_) + " m that period has the wavelength " + number(2 * std::numbers::pi / k_) +
                          " m; give one of them",
                      "wavelength");
        if (!hasPeriod) {
            k_ = k;
            omega_ = angularFrequency(k_, depth_, g_);
            period_ = 2 * std::numbers::pi / omega_;
        }
    }
    wavelength_ = 2 * std::numbers::pi / k_;
    ramp_ = dict.has("ramp") ? dict.get<double>("ramp") : period_;
    if (!(ramp_ >= 0)) dict.fail("expected a ramp time >= 0 [s]", "ramp");
}

double Wave::ramp(double t) const {
    if (t >= ramp_) return 1.0;
    if (t <= 0) return 0.0;
    return 0.5 * (1.0 - std::cos(std::numbers::pi * t / ramp_));
}

Vec3 Wave::velocity(const Vec3& x, double t) const {
    const double r = ramp(t);
    if (r == 0) return Vec3::Zero();
    const double theta = phaseAt(x, t);
    const double z = std::min(heightAboveStillWater(x), r * elevationAt(theta));
    double u = 0, w = 0;
    velocityAt(theta, z, u, w);
    return r * (u * direction_ + w * up_);
}

double Wave::dynamicPressure(const Vec3& x, double t) const {
    const double r = ramp(t), theta = phaseAt(x, t);
    return r * pressureAt(theta, std::min(heightAboveStillWater(x), r * elevationAt(theta)));
}

double Wave::slope(const Vec3& x, double t) const { return ramp(t) * k_ * elevationDerivativeAt(phaseAt(x, t)); }

// (e^{k(z+h)} + e^{-k(z+h)}) / (e^{kh} - e^{-kh}) = (e^{kz} + e^{-k(z+2h)}) / (1 - e^{-2kh}).
double coshRatio(double k, double z, double depth) {
    return (std::exp(k * z) + std::exp(-k * (z + 2 * depth))) / (1.0 - std::exp(-2 * k * depth));
}

double sinhRatio(double k, double z, double depth) {
    return (std::exp(k * z) - std::exp(-k * (z + 2 * depth))) / (1.0 - std::exp(-2 * k * depth));
}

}  // namespace numels::waves
