// The torsional spring and damper against hand values: the angle about the
// axis of rotations about it, about other axes and about an oblique axis,
// body and inertial axes, the wrap at half a turn, the damper on the rate
// about its axis alone; and the rig of a tuned liquid damper (roll free, the
// spring and damper on body x) against the damped oscillator's solution.
#include "ForceModelTesting.hpp"
#include "body/TimeIntegrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace numels::body {
namespace {

using namespace forceTesting;

RigidBodyState turned(double angle, const Vec3& axis) {
    RigidBodyState s;
    s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
    return s;
}

Vec3 momentOf(const ForceModel& model, const RigidBodyState& s) { return model.compute(s, 0.0, StillWater()).moment; }

TEST(TorsionalSpring, RollRestoredByStiffnessTimesAngle) {
    const auto spring = make(R"({"type": "torsionalSpring", "axis": [1, 0, 0], "stiffness": 50})");
    EXPECT_LT(momentOf(*spring, RigidBodyState{}).norm(), 1e-15);  // at its start orientation: nothing
    const Wrench w = spring->compute(turned(10 * degree, Vec3::UnitX()), 0.0, StillWater());
    EXPECT_LT((w.moment - Vec3(-50 * 10 * degree, 0, 0)).norm(), 1e-12);
    EXPECT_EQ(w.force, Vec3::Zero());
    EXPECT_LT((momentOf(*spring, turned(-25 * degree, Vec3::UnitX())) - Vec3(50 * 25 * degree, 0, 0)).norm(), 1e-12);
    // An axis of any length is normalised; a rest angle shifts the zero.
    const auto shifted = make(R"({"type": "torsionalSpring", "axis": [-3, 0, 0], "stiffness": 50, "restAngle": 4})");
    // About -x the roll of +10 degrees is an angle of -10: M = -50 (-10 - 4) deg (-x).
    EXPECT_LT((momentOf(*shifted, turned(10 * degree, Vec3::UnitX())) - Vec3(-50 * 14 * degree, 0, 0)).norm(), 1e-12);
}

TEST(TorsionalSpring, RotationsAboutNormalAxesTurnNothing) {
    const auto spring = make(R"({"type": "torsionalSpring", "axis": [1, 0, 0], "stiffness": 50})");
    EXPECT_LT(momentOf(*spring, turned(20 * degree, Vec3::UnitY())).norm(), 1e-12);
    EXPECT_LT(momentOf(*spring, turned(70 * degree, Vec3(0, 1, -2))).norm(), 1e-12);
}

TEST(TorsionalSpring, ObliqueRotationIsProjectedOnTheAxis) {
    // phi = 0.3 (1, 1, 0)/sqrt(2): the angle about x is 0.3/sqrt(2).
    const auto spring = make(R"({"type": "torsionalSpring", "axis": [1, 0, 0], "stiffness": 20})");
    const auto s = turned(0.3, Vec3(1, 1, 0));
    EXPECT_LT((momentOf(*spring, s) - Vec3(-20 * 0.3 / std::sqrt(2.0), 0, 0)).norm(), 1e-12);
    // q and -q are one orientation.
    auto flipped = s;
    flipped.orientation.coeffs() = -s.orientation.coeffs();
    EXPECT_LT((momentOf(*spring, flipped) - momentOf(*spring, s)).norm(), 1e-12);
}

TEST(TorsionalSpring, BodyAxisTurnsWithTheBodyAndTheAngleDoesNot) {
    // Yawed 0.2 rad about z, axis (1, 0, 1)/sqrt(2): theta = 0.2/sqrt(2) in both frames;
    // the moment is along the axis as given (inertial) or as turned by the yaw (body).
    const auto s = turned(0.2, Vec3::UnitZ());
    const double theta = 0.2 / std::sqrt(2.0);
    const auto inertial = make(R"({"type": "torsionalSpring", "axis": [1, 0, 1], "stiffness": 10})");
    const auto body = make(R"({"type": "torsionalSpring", "axis": [1, 0, 1], "frame": "body", "stiffness": 10})");
    EXPECT_LT((momentOf(*inertial, s) - (-10 * theta) * Vec3(1, 0, 1) / std::sqrt(2.0)).norm(), 1e-12);
    EXPECT_LT((momentOf(*body, s) - (-10 * theta) * Vec3(std::cos(0.2), std::sin(0.2), 1) / std::sqrt(2.0)).norm(),
              1e-12);
}

TEST(TorsionalSpring, AngleWrapsAtHalfATurn) {
    const auto spring = make(R"({"type": "torsionalSpring", "axis": [1, 0, 0], "stiffness": 1})");
    EXPECT_NEAR(momentOf(*spring, turned(170 * degree, Vec3::UnitX())).x(), -170 * degree, 1e-12);
    // 190 degrees is -170: the shorter way round.
    EXPECT_NEAR(momentOf(*spring, turned(190 * degree, Vec3::UnitX())).x(), 170 * degree, 1e-12);
}

TEST(TorsionalDamper, DampsTheRateAboutItsAxisAlone) {
    RigidBodyState s = turned(90 * degree, Vec3::UnitZ());
    s.angularVelocity = Vec3(2, 0, 0.5);  // body axes: inertial (0, 2, 0.5)
    const auto aboutY = make(R"({"type": "torsionalDamper", "axis": [0, 1, 0], "damping": 3})");
    EXPECT_LT((momentOf(*aboutY, s) - Vec3(0, -6, 0)).norm(), 1e-12);
    const auto aboutX = make(R"({"type": "torsionalDamper", "axis": [1, 0, 0], "damping": 3})");
    EXPECT_LT(momentOf(*aboutX, s).norm(), 1e-12);
    // Body x is inertial y after the yaw.
    const auto bodyX = make(R"({"type": "torsionalDamper", "axis": [1, 0, 0], "frame": "body", "damping": 3})");
    EXPECT_LT((momentOf(*bodyX, s) - Vec3(0, -6, 0)).norm(), 1e-12);
    // Oblique: (0, 1, 1)/sqrt(2) . (0, 2, 0.5) = 2.5/sqrt(2); M = -3 (2.5/2) (0, 1, 1).
    const auto oblique = make(R"({"type": "torsionalDamper", "axis": [0, 1, 1], "damping": 3})");
    EXPECT_LT((momentOf(*oblique, s) - Vec3(0, -3.75, -3.75)).norm(), 1e-12);
    EXPECT_EQ(oblique->compute(s, 0.0, StillWater()).force, Vec3::Zero());
}

TEST(TorsionalForces, BadInputIsNamed) {
    EXPECT_NE(errorOf(R"({"type": "torsionalSpring", "axis": [0, 0, 0], "stiffness": 1})")
                  .find("axis: expected a nonzero axis vector, found [0,0,0]"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"type": "torsionalSpring", "axis": [1, 0, 0], "stiffness": -1})")
                  .find("stiffness: expected a torsional stiffness >= 0 [N m/rad]"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"type": "torsionalDamper", "axis": [1, 0, 0], "damping": -2})")
                  .find("damping: expected a torsional damping coefficient >= 0"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"type": "torsionalDamper", "axis": [1, 0, 0], "damping": 2, "frame": "Body"})")
                  .find("did you mean \"body\""),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"type": "torsionalSpring", "axis": [1, 0, 0], "stifness": 1})").find("did you mean \"stiffness\""),
              std::string::npos);
}

// The rig of a tuned liquid damper in vacuum: roll free, I = 2 kg m2, k = 50 N m/rad,
// c = 2 N m s/rad (wn = 5 rad/s, zeta = 0.1), released from its start orientation at
// p0 = 0.5 rad/s: theta = p0/wd exp(-zeta wn t) sin(wd t). The error at t = 2 s after
// strongly coupled implicit-midpoint steps of dt.
double rigError(double dt) {
    const double I = 2.0, k = 50.0, c = 2.0, p0 = 0.5, T = 2.0;
    const TimeIntegrator ti(NewtonEuler(MassProperties{10.0, Vec3(I, 3.0, 4.0).asDiagonal()}, DofMask().set(Dof::roll),
                                        DofFrame::inertial));
    const auto spring = make(R"({"type": "torsionalSpring", "axis": [1, 0, 0], "frame": "body", "stiffness": 50})");
    const auto damper = make(R"({"type": "torsionalDamper", "axis": [1, 0, 0], "frame": "body", "damping": 2})");
    const auto loads = [&](const RigidBodyState& b) {
        Wrench w = spring->compute(b, 0.0, StillWater());
        w += damper->compute(b, 0.0, StillWater());
        return w;
    };
    RigidBodyState s;
    s.angularVelocity = Vec3(p0, 0, 0);
    const int steps = static_cast<int>(std::lround(T / dt));
    for (int n = 0; n < steps; ++n) {
        const Wrench w0 = loads(s);
        RigidBodyState next = ti.advance(s, w0, w0, dt);
        for (int it = 0; it < 100; ++it) {
            const RigidBodyState again = ti.advance(s, w0, loads(next), dt);
            const double change = (again.angularVelocity - next.angularVelocity).norm();
            next = again;
            if (change < 1e-15) break;
        }
        s = next;
    }
    const double wn = std::sqrt(k / I), zeta = c / (2.0 * std::sqrt(k * I)), wd = wn * std::sqrt(1.0 - zeta * zeta);
    const double exact = p0 / wd * std::exp(-zeta * wn * T) * std::sin(wd * T);
    return std::abs(s.rollPitchYaw().x() - exact);
}

TEST(TorsionalForces, TunedLiquidDamperRigRingsDownAsTheDampedOscillator) {
    const double e1 = rigError(0.01), e2 = rigError(0.005);
    EXPECT_LT(e1, 1e-4);
    EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.1);
}

}  // namespace
}  // namespace numels::body
