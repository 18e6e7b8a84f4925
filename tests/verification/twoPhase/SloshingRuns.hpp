// cases/sloshing: the first mode of a closed 2-D rectangular tank (L = 1 m,
// water h = 0.5 m deep), released from rest with eta = a cos(pi x / L),
// a = 5 mm, against linear theory.
//  * Period: the mode's elevation at the end walls, taken as the
//    antisymmetric part of the two wall gauges, eta1 = (h_left - h_right) / 2
//    (the first mode is odd about the centre; the even modes and the second-
//    order part, cos(2 k x) and the mean set-down, are even and drop out).
//    Its zero crossings, linearly interpolated between steps, give
//    T = 2 (t_last - t_first) / (n - 1), against omega^2 = g k tanh(k h).
//  * Damping: the extremes of eta1 between successive crossings (a parabola
//    through the largest sample and its neighbours) and the initial
//    amplitude; ln|eta1| against t by least squares gives the decay rate
//    gamma [1/s], the log decrement per period gamma T. The viscous estimate
//    (cases/sloshing/README.md) is the laminar Stokes-layer dissipation on
//    the bottom and the end walls plus the interior 2 nu k^2.
#pragma once
#include "CaseRunner.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace numels::verification::sloshing {

constexpr double g = 9.81, L = 1.0, depth = 0.5, amplitude = 0.005, nuWater = 1e-6;
constexpr double k = std::numbers::pi / L;

/// omega^2 = g k tanh(k h) [rad/s].
inline double linearOmega() { return std::sqrt(g * k * std::tanh(k * depth)); }

/// The amplitude decay rate of the mode by the laminar boundary layers under
/// its potential-flow slip velocity: bottom and both end walls,
/// sqrt(nu omega / 2) omega^2 / (g L sinh^2 kh) (L/2 + sinh(2kh)/(2k) - h),
/// plus the interior dissipation 2 nu k^2 [1/s].
inline double viscousDecayRate(double nu) {
    const double omega = linearOmega(), kh = k * depth;
    const double layers = std::sqrt(nu * omega / 2) * omega * omega / (g * L * std::pow(std::sinh(kh), 2)) *
                          (L / 2 + std::sinh(2 * kh) / (2 * k) - depth);
    return layers + 2 * nu * k * k;
}

struct ModeHistory {
    std::vector<double> t, eta;  ///< eta1 = (h_left - h_right) / 2 [m] at every step, from t = 0
};

struct ModeFit {
    std::vector<double> crossings;              ///< times of eta1 = 0 [s]
    std::vector<double> peakTimes, peakHeights; ///< |eta1| at its extremes, the first at t = 0
    double period = 0;                          ///< 2 (last - first crossing) / (crossings - 1) [s]
    double decayRate = 0;                       ///< gamma from ln|eta1| = c - gamma t [1/s]
};

/// eta1 from the run's interfaceHeight history (the case's "gauges": left wall first).
inline ModeHistory readGauges(const std::filesystem::path& outputDir) {
    const auto table = ReferenceTable::read(outputDir / "history" / "gauges.csv");
    ModeHistory h;
    h.t = table.column("t [s]");
    const auto left = table.column("h@0 [m]"), right = table.column("h@1 [m]");
    for (std::size_t i = 0; i < left.size(); ++i) h.eta.push_back(0.5 * (left[i] - right[i]));
    return h;
}

inline ModeFit fitMode(const ModeHistory& h) {
    ModeFit fit;
    std::vector<std::size_t> after;  // the first sample past each crossing
    for (std::size_t i = 1; i < h.eta.size(); ++i)
        if ((h.eta[i - 1] > 0) != (h.eta[i] > 0)) {
            fit.crossings.push_back(h.t[i - 1] + h.eta[i - 1] / (h.eta[i - 1] - h.eta[i]) * (h.t[i] - h.t[i - 1]));
            after.push_back(i);
        }
    if (fit.crossings.size() < 2) return fit;
    fit.period = 2 * (fit.crossings.back() - fit.crossings.front()) / static_cast<double>(fit.crossings.size() - 1);
    fit.peakTimes.push_back(h.t.front());
    fit.peakHeights.push_back(std::abs(h.eta.front()));
    for (std::size_t j = 1; j < after.size(); ++j) {
        std::size_t top = after[j - 1];
        for (std::size_t i = after[j - 1]; i < after[j]; ++i)
            if (std::abs(h.eta[i]) > std::abs(h.eta[top])) top = i;
        if (top == after[j - 1] || top + 1 >= after[j]) continue;  // no sample on each side
        // The parabola through the three samples about the extreme (steps may differ in length),
        // in Newton's form: y = y0 + d01 (t - t0) + c2 (t - t0) (t - t1).
        const double t0 = h.t[top - 1], t1 = h.t[top], t2 = h.t[top + 1];
        const double y0 = std::abs(h.eta[top - 1]), y1 = std::abs(h.eta[top]), y2 = std::abs(h.eta[top + 1]);
        const double d01 = (y1 - y0) / (t1 - t0), d12 = (y2 - y1) / (t2 - t1), c2 = (d12 - d01) / (t2 - t0);
        const double tp = c2 < 0 ? 0.5 * (t0 + t1) - d01 / (2 * c2) : t1;
        fit.peakTimes.push_back(tp);
        fit.peakHeights.push_back(y0 + d01 * (tp - t0) + c2 * (tp - t0) * (tp - t1));
    }
    double st = 0, sy = 0, stt = 0, sty = 0;
    const double n = static_cast<double>(fit.peakTimes.size());
    for (std::size_t i = 0; i < fit.peakTimes.size(); ++i) {
        const double t = fit.peakTimes[i], y = std::log(fit.peakHeights[i]);
        st += t, sy += y, stt += t * t, sty += t * y;
    }
    fit.decayRate = -(n * sty - st * sy) / (n * stt - st * st);
    return fit;
}

}  // namespace numels::verification::sloshing
