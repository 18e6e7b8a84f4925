// cases/forcedSloshing: the sloshing tank (L = 1 m, water h = 0.5 m, 40 x 30
// cells, HRIC) moved along x by a prescribed x_T = A cos(omega t), A = 1 mm,
// omega = 0.9 omega_1, from rest with a flat surface. The wall gauges against
// the linear modal solution. In the tank's frame, with
// eta = sum over odd n of b_n(t) cos(k_n x), k_n = n pi / L and
// omega_n^2 = g k_n tanh(k_n h), each mode is an oscillator forced by the
// tank's acceleration through the tilt x - L/2 = sum d_n cos(k_n x),
// d_n = -4 L / (n pi)^2:
//     b_n'' + omega_n^2 b_n = -(omega_n^2 / g) d_n x_T''
//     b_n(t) = F_n (cos omega t - cos omega_n t) / (omega_n^2 - omega^2),
//     F_n = (omega_n^2 / g) d_n A omega^2
// (the quasi-static limit is the tilt of a tank accelerating at x_T'').
// The first mode beats with the forcing, to 1 cm at the walls over the 6 s.
// Error measure: the RMS difference over the run at each wall gauge, over
// the largest linear elevation there.
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace numels::verification {
namespace {

constexpr double g = 9.81, L = 1.0, h = 0.5, A = 0.001;

double linearElevation(double x, double t, double omega) {
    double eta = 0;
    for (int n = 1; n < 400; n += 2) {
        const double k = n * std::numbers::pi / L;
        const double omegaN2 = g * k * std::tanh(k * h);
        const double d = -4.0 * L / (n * n * std::numbers::pi * std::numbers::pi);
        const double F = omegaN2 / g * d * A * omega * omega;
        eta += F * (std::cos(omega * t) - std::cos(std::sqrt(omegaN2) * t)) / (omegaN2 - omega * omega) * std::cos(k * x);
    }
    return eta;
}

TEST(ForcedSloshing, WallElevationsFollowTheLinearModalSolution) {
    TwoPhaseRun run("forcedSloshing", {"time.writeInterval=10"});
    run.loop->run();
    const double omega1 = std::sqrt(g * std::numbers::pi / L * std::tanh(std::numbers::pi * h / L));
    const double omega = 0.9 * omega1;
    const auto history = ReferenceTable::read(run.outputDir / "history" / "gauges.csv");
    const auto& t = history.column("t [s]");
    const double gaugeX[2] = {0.0125, 0.9875};
    for (int gauge = 0; gauge < 2; ++gauge) {
        const auto& level = history.column("h@" + std::to_string(gauge) + " [m]");
        double sum = 0, largest = 0;
        for (std::size_t i = 0; i < t.size(); ++i) {
            const double linear = linearElevation(gaugeX[gauge], t[i], omega);
            sum += std::pow(level[i] - h - linear, 2);
            largest = std::max(largest, std::abs(linear));
        }
        const double rms = std::sqrt(sum / static_cast<double>(t.size())) / largest;
        RecordProperty("rmsOverLargest" + std::to_string(gauge), std::to_string(rms));
        RecordProperty("largestLinear" + std::to_string(gauge), std::to_string(largest));
        EXPECT_GT(largest, 0.008) << "the first mode has grown";
        EXPECT_LT(rms, 0.05) << "gauge " << gauge;
    }
}

}  // namespace
}  // namespace numels::verification
