// The force models against hand values: a thruster at 10 degrees off the
// centre of mass of a yawed body, the paper's thrust schedule switching at
// its times, a spring, a damper and body-fixed constant loads; tables out of
// time order and misspelt keys are input errors.
#include "ForceModelTesting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace numels::body {
namespace {

using namespace forceTesting;

TEST(Thruster, TenDegreesAtAPortJetOfAYawedBody) {
    const auto thruster = make(R"({"type": "thruster", "point": [-4.5, 1.5, 0.25], "thrust": 14500, "angle": 10})");
    RigidBodyState s;
    s.position = Vec3(100, 50, 0.3);
    s.orientation = RigidBodyState::fromRollPitchYaw(Vec3(0, 0, 30 * degree));
    const Wrench w = thruster->compute(s, 20.0, StillWater());
    // Body axes: T (cos 10, sin 10, 0) at r; inertial = yaw 30 deg applied to both.
    const Vec3 Tb(14500 * std::cos(10 * degree), 14500 * std::sin(10 * degree), 0);
    const Vec3 Mb = Vec3(-4.5, 1.5, 0.25).cross(Tb);
    EXPECT_LT((w.force - s.orientation * Tb).norm(), 1e-9);
    EXPECT_LT((w.moment - s.orientation * Mb).norm(), 1e-9);
    // By hand: Mb = (-0.25 Ty, 0.25 Tx, -4.5 Ty - 1.5 Tx).
    EXPECT_NEAR(Mb.z(), -4.5 * 14500 * std::sin(10 * degree) - 1.5 * 14500 * std::cos(10 * degree), 1e-9);
}

TEST(Thruster, PapersThrustScheduleSwitchesAtItsTimes) {
    const auto thruster = make(R"({"type": "thruster", "point": [0, 0, 0.25], "thrust": {"table":
        [[0, 15000], [47, 25000], [90.5, 30000], [105, 40000], [192, 45000], [230, 50000]], "interpolation": "step"}})");
    const auto thrustAt = [&](double t) { return thruster->compute(RigidBodyState{}, t, StillWater()).force.x(); };
    EXPECT_EQ(thrustAt(0.0), 15000);
    EXPECT_EQ(thrustAt(46.999), 15000);
    EXPECT_EQ(thrustAt(47.0), 25000);
    EXPECT_EQ(thrustAt(90.4999), 25000);
    EXPECT_EQ(thrustAt(90.5), 30000);
    EXPECT_EQ(thrustAt(191.9), 40000);
    EXPECT_EQ(thrustAt(262.0), 50000);  // holds its last setting
    const auto ramp = make(R"({"type": "thruster", "point": [0, 0, 0], "thrust": {"table": [[0, 0], [10, 1000]]}})");
    EXPECT_NEAR(ramp->compute(RigidBodyState{}, 2.5, StillWater()).force.x(), 250.0, 1e-12);  // linear by default
}

TEST(Thruster, TableOutOfTimeOrderAndBadKeysAreInputErrors) {
    EXPECT_NE(errorOf(R"({"type": "thruster", "point": [0, 0, 0], "thrust": {"table": [[0, 1], [47, 2], [40, 3]]}})")
                  .find("thrust.table[2]: time 40 s is out of time order (after 47 s)"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"type": "thruster", "point": [0, 0, 0], "thrust": {"table": [[0, 1]], "interpolation": "cubic"}})")
                  .find("expected \"step\" or \"linear\""),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"type": "thruster", "point": [0, 0, 0], "thrust": 1, "angel": 5})").find("did you mean \"angle\""),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"type": "thruster", "point": [0, 0, 0], "thrust": "high"})").find("expected a number [N]"),
              std::string::npos);
}

TEST(Spring, PullsTowardsItsAnchorByStretchTimesStiffness) {
    const auto spring = make(R"({"type": "spring", "anchor": [0, 0, -1], "point": [0.5, 0, 0], "stiffness": 200, "restLength": 0.5})");
    RigidBodyState s;  // the body point is at (0.5, 0, 0): |d| = sqrt(0.25 + 1)
    const Wrench w = spring->compute(s, 0.0, StillWater());
    const Vec3 d(0.5, 0, 1);
    const Vec3 expected = -200 * (d.norm() - 0.5) * d / d.norm();
    EXPECT_LT((w.force - expected).norm(), 1e-12);
    EXPECT_LT((w.moment - Vec3(0.5, 0, 0).cross(expected)).norm(), 1e-12);
}

TEST(Damper, OpposesThePointVelocityOfATurningBody) {
    const auto damper = make(R"({"type": "damper", "point": [1, 0, 0], "damping": 10})");
    RigidBodyState s;
    s.velocity = Vec3(2, 0, 0);
    s.angularVelocity = Vec3(0, 0, 3);  // the point moves at (2, 3, 0)
    const Wrench w = damper->compute(s, 0.0, StillWater());
    EXPECT_LT((w.force - Vec3(-20, -30, 0)).norm(), 1e-12);
    EXPECT_LT((w.moment - Vec3(0, 0, -30)).norm(), 1e-12);
}

TEST(ConstantLoad, BodyFrameLoadsTurnWithTheBody) {
    RigidBodyState s;
    s.orientation = RigidBodyState::fromRollPitchYaw(Vec3(0, 0, 90 * degree));
    const auto inertial = make(R"({"type": "constantForce", "force": [100, 0, 0]})")->compute(s, 0, StillWater());
    const auto body = make(R"({"type": "constantForce", "force": [100, 0, 0], "frame": "body"})")->compute(s, 0, StillWater());
    EXPECT_LT((inertial.force - Vec3(100, 0, 0)).norm(), 1e-12);
    EXPECT_LT((body.force - Vec3(0, 100, 0)).norm(), 1e-12);
    const auto moment = make(R"({"type": "constantMoment", "moment": [0, 5, 0], "frame": "body"})")->compute(s, 0, StillWater());
    EXPECT_LT((moment.moment - Vec3(-5, 0, 0)).norm(), 1e-12);
    EXPECT_NE(errorOf(R"({"type": "constantForce", "force": [1, 0, 0], "frame": "Body"})").find("did you mean \"body\""),
              std::string::npos);
}

}  // namespace
}  // namespace numels::body
