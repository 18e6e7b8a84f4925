// The wave theories against their own equations: the dispersion relation,
// continuity, the free-surface and bottom conditions (airy exactly to first
// order), Euler's equation to second order (stokes2), the ramp; and the
// inputs a wave refuses.
#include "InputError.hpp"
#include "waves/Dispersion.hpp"
#include "waves/Wave.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace numels::waves {
namespace {

using ::testing::HasSubstr;
constexpr double g = 9.81, pi = std::numbers::pi;
const WaveContext context{Vec3(0, 0, -g), 0.0};

std::unique_ptr<Wave> makeWave(const std::string& json) {
    return registry::Registry<Wave>::instance().create(context, Dict::parse(json, "case.json"));
}

std::string waveError(const std::string& json) {
    try {
        makeWave(json);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(Dispersion, WavenumberSolvesTheRelationFromShallowToDeepWater) {
    for (double h : {0.05, 0.5, 5.0, 500.0})
        for (double T : {0.5, 1.2, 8.0}) {
            const double omega = 2 * pi / T, k = wavenumber(omega, h, g);
            EXPECT_NEAR(g * k * std::tanh(k * h), omega * omega, 1e-12 * omega * omega) << "h " << h << " T " << T;
            EXPECT_NEAR(angularFrequency(k, h, g), omega, 1e-12 * omega);
        }
    // Deep water: lambda = g T^2 / (2 pi); the first sloshing mode of a 0.9 m tank with 93 mm of water: T = 1.917 s.
    EXPECT_NEAR(2 * pi / wavenumber(2 * pi, 1000.0, g), g / (2 * pi), 1e-12);
    EXPECT_NEAR(2 * pi / angularFrequency(pi / 0.9, 0.093, g), 1.917, 5e-4);
}

TEST(AiryWave, PeriodOrWavelengthGivesTheOtherAndBothMustAgree) {
    const auto byPeriod = makeWave(R"({"type": "airy", "height": 0.02, "period": 1.2, "depth": 0.6})");
    const auto byLength =
        makeWave(R"({"type": "airy", "height": 0.02, "wavelength": )" + std::to_string(byPeriod->wavelength()) +
                 R"(, "depth": 0.6})");
    EXPECT_NEAR(byLength->period(), 1.2, 1e-5);
    EXPECT_NEAR(byPeriod->wavelength(), 2 * pi / wavenumber(2 * pi / 1.2, 0.6, g), 1e-12);
    EXPECT_THAT(waveError(R"({"type": "airy", "height": 0.02, "period": 1.2, "wavelength": 2.5, "depth": 0.6})"),
                HasSubstr("contradict the dispersion relation"));
    EXPECT_THAT(waveError(R"({"type": "airy", "height": 0.02, "depth": 0.6})"), HasSubstr("give the period or the wavelength"));
    EXPECT_THAT(waveError(R"({"type": "airy", "height": -1, "period": 1, "depth": 0.6})"), HasSubstr("height > 0"));
    EXPECT_THAT(waveError(R"({"type": "airy", "height": 0.1, "period": 1, "depth": 0.6, "direction": [0, 0, 1]})"),
                HasSubstr("horizontal part"));
    EXPECT_THAT(waveError(R"({"type": "airy", "height": 0.1, "period": 1, "depht": 0.6})"), HasSubstr("depth"));
}

// Continuity du/dx + dw/dz = 0 and the bottom's w = 0, by central differences.
void expectIncompressibleWithAStillBottom(const Wave& wave, double t) {
    const double h = wave.depth(), d = 1e-5 * wave.wavelength();
    for (double x : {0.1, 0.7, 1.3})
        for (double z : {-0.9 * h, -0.5 * h, -0.1 * h}) {
            const double dudx = (wave.velocity({x + d, 0, z}, t).x() - wave.velocity({x - d, 0, z}, t).x()) / (2 * d);
            const double dwdz = (wave.velocity({x, 0, z + d}, t).z() - wave.velocity({x, 0, z - d}, t).z()) / (2 * d);
            EXPECT_NEAR(dudx + dwdz, 0.0, 1e-6 * wave.omega()) << "x " << x << " z " << z;
        }
    EXPECT_NEAR(wave.velocity({0.3, 0, -h}, t).z(), 0.0, 1e-12);
}

TEST(AiryWave, SatisfiesContinuityAndTheLinearSurfaceConditions) {
    const auto wave = makeWave(R"({"type": "airy", "height": 0.02, "period": 1.2, "depth": 0.6, "ramp": 0})");
    const double t = 0.37, a = 0.01;
    expectIncompressibleWithAStillBottom(*wave, t);
    // Kinematic: d(eta)/dt = w at z = 0; dynamic: p_d = g eta at z = 0; where
    // the surface is above z = 0 (an eighth of a wavelength either side of the crest).
    const double crest = wave->omega() * t / wave->wavenumber();
    for (double x : {crest - wave->wavelength() / 8, crest, crest + wave->wavelength() / 8}) {
        const double dt = 1e-6;
        const double detadt = (wave->elevation({x, 0, 0}, t + dt) - wave->elevation({x, 0, 0}, t - dt)) / (2 * dt);
        EXPECT_NEAR(detadt, wave->velocity({x, 0, 0}, t).z(), 1e-7);
        EXPECT_NEAR(wave->dynamicPressure({x, 0, 0}, t), g * wave->elevation({x, 0, 0}, t), 1e-12);
    }
    // A crest at the origin at t = 0, the amplitude H/2, travelling along +x.
    EXPECT_NEAR(wave->elevation({0, 0, 0}, 0.0), a, 1e-15);
    EXPECT_NEAR(wave->elevation({0.25 * wave->wavelength(), 0, 0}, 0.25 * wave->period()), a, 1e-12);
}

// The residual of Euler's equation for the dynamic pressure,
// Du/Dt = -grad(p_d), by differences, at a point under the surface.
double eulerResidual(const Wave& wave, const Vec3& x, double t) {
    const double d = 1e-4 * wave.wavelength(), dt = 1e-4 * wave.period();
    const Vec3 u = wave.velocity(x, t);
    const Vec3 dudt = (wave.velocity(x, t + dt) - wave.velocity(x, t - dt)) / (2 * dt);
    Vec3 convective = Vec3::Zero(), gradP = Vec3::Zero();
    for (int i : {0, 2}) {
        const Vec3 e = Vec3::Unit(i) * d;
        convective += u[i] * (wave.velocity(x + e, t) - wave.velocity(x - e, t)) / (2 * d);
        gradP[i] = (wave.dynamicPressure(x + e, t) - wave.dynamicPressure(x - e, t)) / (2 * d);
    }
    return (dudt + convective + gradP).norm();
}

TEST(Stokes2Wave, HoldsEulersEquationToSecondOrderAndIsIncompressible) {
    const std::string rest = R"(, "period": 1.2, "depth": 0.6, "ramp": 0})";
    const auto steep = makeWave(R"({"type": "stokes2", "height": 0.08)" + rest);
    const auto half = makeWave(R"({"type": "stokes2", "height": 0.04)" + rest);
    expectIncompressibleWithAStillBottom(*steep, 0.21);
    // The residual is third order in the amplitude: halving H divides it by about 8 (airy's: 4).
    double big = 0, small = 0;
    for (double x : {0.05, 0.6})
        for (double z : {-0.45, -0.2, -0.05}) {
            big += eulerResidual(*steep, {x, 0, z}, 0.21);
            small += eulerResidual(*half, {x, 0, z}, 0.21);
        }
    EXPECT_GT(big / small, 7.0);
    // Both surface conditions at z = eta, to third order too:
    // d(eta)/dt + u d(eta)/dx = w, and p_d = g eta (the total pressure is zero).
    const auto surfaceResiduals = [](const Wave& w) {
        double kinematic = 0, dynamic = 0;
        const double t = 0.21, d = 1e-6;
        for (double x : {0.05, 0.3, 0.6, 0.9}) {
            const double eta = w.elevation({x, 0, 0}, t);
            const double detadt = (w.elevation({x, 0, 0}, t + d) - w.elevation({x, 0, 0}, t - d)) / (2 * d);
            const double detadx = (w.elevation({x + d, 0, 0}, t) - w.elevation({x - d, 0, 0}, t)) / (2 * d);
            const Vec3 u = w.velocity({x, 0, eta}, t);
            kinematic += std::abs(detadt + u.x() * detadx - u.z());
            dynamic += std::abs(w.dynamicPressure({x, 0, eta}, t) - g * eta);
        }
        return std::pair(kinematic, dynamic);
    };
    const auto [kinSteep, dynSteep] = surfaceResiduals(*steep);
    const auto [kinHalf, dynHalf] = surfaceResiduals(*half);
    EXPECT_GT(kinSteep / kinHalf, 7.0);
    EXPECT_GT(dynSteep / dynHalf, 7.0);
    // Higher crests, flatter troughs; crest to trough H.
    const double crest = steep->elevation({0, 0, 0}, 0), trough = steep->elevation({0.5 * steep->wavelength(), 0, 0}, 0);
    EXPECT_GT(crest, 0.04);
    EXPECT_GT(trough, -0.04);
    EXPECT_NEAR(crest - trough, 0.08, 1e-12);
    EXPECT_THAT(waveError(R"({"type": "stokes2", "height": 0.05, "period": 4, "depth": 0.1})"), HasSubstr("Ursell"));
}

TEST(Stokes2Wave, ItsFirstOrderIsAirysAndItsSecondVanishesInDeepWater) {
    // Tiny steepness: the same as airy to second order in H.
    const auto s = makeWave(R"({"type": "stokes2", "height": 1e-4, "period": 1.2, "depth": 0.6, "ramp": 0})");
    const auto a = makeWave(R"({"type": "airy", "height": 1e-4, "period": 1.2, "depth": 0.6, "ramp": 0})");
    EXPECT_NEAR(s->elevation({0.3, 0, 0}, 0.1), a->elevation({0.3, 0, 0}, 0.1), 1e-7);
    // Deep water: the second-order velocity is e^{-2kh} small; eta's second harmonic is k a^2 / 2.
    const auto deep = makeWave(R"({"type": "stokes2", "height": 0.1, "period": 1.0, "depth": 50, "ramp": 0})");
    const auto deepAiry = makeWave(R"({"type": "airy", "height": 0.1, "period": 1.0, "depth": 50, "ramp": 0})");
    const double k = deep->wavenumber();
    EXPECT_NEAR((deep->velocity({0.2, 0, -0.1}, 0.3) - deepAiry->velocity({0.2, 0, -0.1}, 0.3)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(deep->elevation({0, 0, 0}, 0) - 0.05, k * 0.05 * 0.05 / 2, 1e-9);
}

TEST(Wave, RampsFromRestOverItsRampTimeAndRunsAlongItsDirection) {
    const auto wave =
        makeWave(R"({"type": "airy", "height": 0.02, "period": 1.0, "depth": 0.6, "direction": [0, 2, 0.5]})");
    EXPECT_DOUBLE_EQ(wave->rampTime(), 1.0);  // one period by default
    EXPECT_EQ(wave->elevation({0, 0, 0}, 0.0), 0.0);
    EXPECT_NEAR(wave->ramp(0.5), 0.5, 1e-15);
    EXPECT_EQ(wave->ramp(1.0), 1.0);
    EXPECT_NEAR(wave->direction().y(), 1.0, 1e-15);  // the vertical part dropped
    // Along y: the crest at y = lambda/4 a quarter period later, and no change along x.
    EXPECT_NEAR(wave->elevation({0, 0.25 * wave->wavelength(), 0}, 2.25), 0.01, 1e-12);
    EXPECT_NEAR(wave->elevation({0.37, 0.25 * wave->wavelength(), 0}, 2.25), 0.01, 1e-12);
    // Above the surface the velocity is the surface's.
    const double eta = wave->elevation({0.2, 0, 0}, 3.1);
    EXPECT_NEAR((wave->velocity({0.2, 0, eta + 0.3}, 3.1) - wave->velocity({0.2, 0, eta}, 3.1)).norm(), 0.0, 1e-14);
}

}  // namespace
}  // namespace numels::waves
