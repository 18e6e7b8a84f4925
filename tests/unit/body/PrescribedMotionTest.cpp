// Prescribed motion: the values of each kind, and velocities and body-axis
// angular velocities that are the time derivatives of the pose (central
// differences); bad input named.
#include "InputError.hpp"
#include "body/PrescribedMotion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace numels::body {
namespace {

PrescribedMotion motion(const std::string& json) { return PrescribedMotion::read(Dict::parse(json, "case.json")); }

TEST(PrescribedMotion, KindsGiveTheirValues) {
    const auto m = motion(R"({"heave": {"type": "sine", "amplitude": 0.02, "period": 1.1},
                              "surge": {"type": "constantVelocity", "velocity": -2},
                              "pitch": {"type": "table", "table": [[0, 0], [2, 4], [3, 4]]}})");
    RigidBodyState start;
    start.position = Vec3(1, 2, 3);
    const auto s = m.at(start, 0.275);  // a quarter period
    EXPECT_NEAR(s.position.z(), 3.02, 1e-15);
    EXPECT_NEAR(s.position.x(), 1 - 0.55, 1e-15);
    EXPECT_NEAR(s.rollPitchYaw().y(), 0.55 * std::numbers::pi / 180, 1e-15);
    EXPECT_NEAR(m.at(start, 2.5).rollPitchYaw().y(), 4 * std::numbers::pi / 180, 1e-15);
    EXPECT_TRUE(m.given().free(Dof::pitch));
    EXPECT_FALSE(m.given().free(Dof::roll));
}

TEST(PrescribedMotion, VelocitiesAreTheDerivativesOfThePose) {
    const auto m = motion(R"({"sway": {"type": "sine", "amplitude": 0.3, "period": 2, "phase": 30},
                              "roll": {"type": "sine", "amplitude": 12, "period": 1.7},
                              "pitch": {"type": "sine", "amplitude": 7, "period": 2.3, "phase": 45},
                              "yaw": {"type": "constantVelocity", "velocity": 20}})");
    const RigidBodyState start;
    for (const double t : {0.1, 0.77, 1.9}) {
        const double h = 1e-6;
        const auto s = m.at(start, t), before = m.at(start, t - h), after = m.at(start, t + h);
        EXPECT_LT((s.velocity - (after.position - before.position) / (2 * h)).norm(), 1e-8);
        // Body-axis rates: R^T dR/dt is the cross matrix of w.
        const Mat3 W = s.rotation().transpose() * (after.rotation() - before.rotation()) / (2 * h);
        EXPECT_LT((Vec3(W(2, 1), W(0, 2), W(1, 0)) - s.angularVelocity).norm(), 1e-7) << "t = " << t;
    }
}

TEST(PrescribedMotion, BadInputIsNamed) {
    auto errorOf = [](const std::string& json) {
        try {
            motion(json);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(errorOf(R"({"heave": {"type": "sin", "amplitude": 1, "period": 1}})").find("did you mean \"sine\""),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"heave": {"type": "sine", "amplitude": 1, "period": 0}})").find("period > 0"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"heave": {"type": "sine", "amplitude": 1, "period": 1, "frequency": 2}})")
                  .find("unknown key \"frequency\""),
              std::string::npos);
}

}  // namespace
}  // namespace numels::body
