// The gauge analysis on records made from known waves: the harmonic, the
// up-crossing period, the wavenumber from phases, the incident and reflected
// amplitudes (Goda & Suzuki), the loss per wavelength.
#include "waves/WaveAnalysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace numels::waves::analysis {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double omega = 2 * pi / 1.2, k = 2.9, aI = 0.01, aR = 0.002;

// Incident a_I cos(kx - wt) and reflected a_R cos(kx + wt + 0.7), sampled every 10 ms for 12 s.
std::vector<double> record(double x, std::vector<double>& t) {
    std::vector<double> eta;
    t.clear();
    for (int i = 0; i <= 1200; ++i) {
        const double ti = 0.01 * i;
        t.push_back(ti);
        eta.push_back(aI * std::cos(k * x - omega * ti) + aR * std::cos(k * x + omega * ti + 0.7) + 0.001);
    }
    return eta;
}

TEST(WaveAnalysis, FitsTheHarmonicAndThePeriodOfARecord) {
    std::vector<double> t;
    std::vector<double> eta;
    for (int i = 0; i <= 2000; ++i) {
        t.push_back(0.005 * i);
        eta.push_back(0.02 + 0.01 * std::cos(omega * t.back() - 0.4) + 0.002 * std::cos(2 * omega * t.back()));
    }
    const Harmonic h = fitHarmonic(t, eta, omega, 1.0, 9.0);
    EXPECT_NEAR(h.mean, 0.02, 1e-12);
    EXPECT_NEAR(h.amplitude, 0.01, 1e-12);
    EXPECT_NEAR(h.phase, 0.4, 1e-10);
    EXPECT_NEAR(h.second, 0.002, 1e-12);
    EXPECT_NEAR(upCrossingPeriod(t, eta, 1.0, 9.0), 1.2, 1e-4);
    EXPECT_THROW(fitHarmonic(t, eta, omega, 20.0, 30.0), std::invalid_argument);
}

TEST(WaveAnalysis, SeparatesIncidentAndReflectedWavesFromTwoGaugesOrMore) {
    std::vector<double> t;
    const double lambda = 2 * pi / k;
    const std::vector<double> x{1.0, 1.0 + 0.2 * lambda, 1.0 + 0.37 * lambda};
    std::vector<Harmonic> h;
    for (double xi : x) {
        const std::vector<double> eta = record(xi, t);
        h.push_back(fitHarmonic(t, eta, omega, 0.0, 12.0));
    }
    const Reflection two = separateReflection(std::span(x).first(2), std::span(h).first(2), k);
    EXPECT_NEAR(two.incident, aI, 1e-9);
    EXPECT_NEAR(two.reflected, aR, 1e-9);
    EXPECT_NEAR(two.coefficient(), 0.2, 1e-7);
    const Reflection three = separateReflection(x, h, k);
    EXPECT_NEAR(three.coefficient(), 0.2, 1e-7);
    // Half a wavelength apart, two gauges cannot tell the waves apart.
    const std::vector<double> tooFar{1.0, 1.0 + 0.5 * lambda};
    const std::vector<double> far = record(tooFar[1], t);
    std::vector<Harmonic> hh{h[0], fitHarmonic(t, far, omega, 0.0, 12.0)};
    EXPECT_THROW(separateReflection(tooFar, hh, k), std::invalid_argument);
}

TEST(WaveAnalysis, FindsTheWavenumberFromPhasesAndTheLossAlongTheGauges) {
    std::vector<double> x, phase, amplitude;
    for (int i = 0; i < 8; ++i) {
        x.push_back(0.8 * i);  // more than half a wavelength apart: unwrapped by the guess
        phase.push_back(std::remainder(k * x.back() + 0.3, 2 * pi));
        amplitude.push_back(0.01 * std::exp(-0.01 * x.back()));
    }
    EXPECT_NEAR(wavenumberFromPhases(x, phase, 0.95 * k), k, 1e-12);
    EXPECT_NEAR(lossPerWavelength(x, amplitude, 2.0), 1 - std::exp(-0.02), 1e-12);
}

}  // namespace
}  // namespace numels::waves::analysis
