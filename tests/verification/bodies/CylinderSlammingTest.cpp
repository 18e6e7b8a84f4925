// The cylinder of cases/cylinderSlamming (D = 0.11 m, 2-D, the mesh moving
// with it) entering calm water at a prescribed constant V = 2.955 m/s. Its
// slamming coefficient, the vertical force per metre less the still-water
// buoyancy of the submerged segment, over rho V^2 D / 2, against Campbell &
// Weynberg's fit Cs = 5.15 [D / (D + 19 s) + 0.107 s / D] (s the penetration;
// tests/verification/data/campbell_weynberg1980_cylinder_slamming_coefficient.csv
// gives its source): within 10 % for 0.03 <= s/D <= 0.15. Closer to first
// contact the wetted width spans few cells; deeper, numels falls short of
// the fit by up to a fifth (cases/cylinderSlamming/README.md).
// And the same cylinder deep in water (no free surface: the still-water level
// above the domain) heaving as z = A sin(omega t): the pressure force is its
// buoyancy plus the added mass of a circle, rho pi R^2 per unit length,
// times minus its acceleration, within 5 % while the acceleration is above
// half its amplitude, from an eighth of a period on. Where the body meets no free surface, the loads of the
// moving mesh carry no error of that size.
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

// A namespace of its own: test files compile in batches (tests/CMakeLists.txt).
namespace numels::verification::cylinderSlamming {
namespace {

constexpr double diameter = 0.11, speed = 2.955, rhoWater = 1000, span = 0.01, gap = 0.002, g = 9.81;

// Area of the circle's segment below the still-water level at penetration s.
double segmentArea(double s) {
    const double r = diameter / 2, h = std::min(s, diameter);
    return r * r * std::acos((r - h) / r) - (r - h) * std::sqrt(2 * r * h - h * h);
}

double campbellWeynberg(double s) { return 5.15 * (diameter / (diameter + 19 * s) + 0.107 * s / diameter); }

TEST(CylinderSlamming, AtConstantSpeedTheSlammingCoefficientFollowsCampbellAndWeynberg) {
    TwoPhaseRun run("cylinderSlamming",
                    {R"(bodies.0.motion={"type":"prescribed","heave":{"type":"constantVelocity","velocity":-2.955}})",
                     "time.endTime=0.0063", "time.writeInterval=100"});
    run.loop->run();
    const auto history = ReferenceTable::read(run.outputDir / "history" / "cylinder.csv");
    const auto t = history.column("t [s]"), fz = history.column("Fz [N]");
    const double contact = gap / speed;
    int checked = 0;
    double worst = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double s = speed * (t[i] - contact);
        if (s < 0.03 * diameter || s > 0.15 * diameter) continue;
        const double slamming = fz[i] / span - rhoWater * g * segmentArea(s);
        const double cs = slamming / (0.5 * rhoWater * speed * speed * diameter);
        worst = std::max(worst, std::abs(cs / campbellWeynberg(s) - 1));
        EXPECT_NEAR(cs / campbellWeynberg(s), 1.0, 0.1) << "s/D = " << s / diameter;
        ++checked;
    }
    RecordProperty("worstRelativeDifference", std::to_string(worst));
    EXPECT_GT(checked, 50);
}

TEST(SubmergedCylinder, HeavingInASineFeelsItsBuoyancyAndTheAddedMassOfACircle) {
    const double amplitude = 0.01, period = 0.5, omega = 2 * std::numbers::pi / period;
    TwoPhaseRun run("cylinderSlamming",
                    {R"(initial.alpha={"value":1})", "physics.referenceLevel=2",
                     R"(bodies.0.motion={"type":"prescribed","heave":{"type":"sine","amplitude":0.01,"period":0.5}})",
                     "schemes.time=\"CrankNicolson\"", "time.endTime=0.25", "time.maxDeltaT=0.002",
                     "time.maxGravityNumber=1e9", "time.writeInterval=100"});
    run.loop->run();
    const auto history = ReferenceTable::read(run.outputDir / "history" / "cylinder.csv");
    const auto t = history.column("t [s]"), fz = history.column("pressure Fz [N]");
    const double area = std::numbers::pi * diameter * diameter / 4;
    const double buoyancy = rhoWater * g * area * span, addedMass = rhoWater * area * span;
    const double peak = amplitude * omega * omega;
    int checked = 0;
    double worst = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double acceleration = -peak * std::sin(omega * t[i]);
        // After the impulsive start (the sine starts at full speed) has settled.
        if (t[i] < period / 8 || std::abs(acceleration) < 0.5 * peak) continue;
        const double ratio = (fz[i] - buoyancy) / (-addedMass * acceleration);
        worst = std::max(worst, std::abs(ratio - 1));
        EXPECT_NEAR(ratio, 1.0, 0.05) << "t = " << t[i];
        ++checked;
    }
    RecordProperty("worstRelativeDifference", std::to_string(worst));
    EXPECT_GT(checked, 30);
}

}  // namespace
}  // namespace numels::verification::cylinderSlamming
