// motion rigidBody6DoF on its coupling interface (predict, correct until the
// pose stops changing, accept), with no fluid: a compound pendulum, a body of
// mass m = 2 kg and I_G = 0.1 kg m2 hung on a pivot d = 0.5 m above its
// centre of mass, roll free, started with 10 deg/s. Small swings have the
// period T = 2 pi sqrt(I_P / (m g d)), I_P = I_G + m d^2; the centre of mass
// stays d from the pivot; pitch and yaw stay exactly zero; the step is
// second order. And a body confined to a line or a plane slides under its
// projected weight.
#include "dictionary/Dict.hpp"
#include "motion/RigidBodyMotion.hpp"
#include "registry/Registry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace numels::motion {
namespace {

constexpr double mass = 2.0, inertia = 0.1, d = 0.5, g = 9.81;

class NoFlow : public body::FlowView {
public:
    Vec3 velocity(const Vec3&) const override { return Vec3::Zero(); }
    double density(const Vec3&) const override { return 0.0; }
};

const Dict body = Dict::parse(R"({"name": "pendulum", "patches": ["p"], "mass": 2, "centreOfMass": [0, 0, 0],
                                  "inertia": [[0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]]})",
                              "case.json");

std::unique_ptr<MeshMotion> pendulum() {
    const Dict motion = Dict::parse(R"({"type": "rigidBody6DoF", "dof": ["roll"], "pivot": [0, 0, 0.5],
                                        "angularVelocity": [10, 0, 0]})",
                                    "case.json");
    return registry::Registry<MeshMotion>::instance().create({&body, Vec3(0, 0, -g)}, motion);
}

// Steps to endTime; the roll angle [rad] after each step.
std::vector<double> swing(MeshMotion& m, double dt, double endTime, double* worstArm = nullptr) {
    const NoFlow flow;
    m.accept({}, flow, 0.0);  // the loads of the start, as a solver mode gives them
    std::vector<double> roll;
    const int steps = static_cast<int>(std::lround(endTime / dt));
    for (int n = 0; n < steps; ++n) {
        m.predict(n * dt, dt);
        for (int k = 0; k < 100 && m.correct({}, flow) > 1e-14; ++k) {
        }
        m.accept({}, flow, (n + 1) * dt);
        const auto s = m.at((n + 1) * dt).state;
        roll.push_back(s.rollPitchYaw().x());
        EXPECT_EQ(s.rollPitchYaw().y(), 0.0);
        EXPECT_EQ(s.rollPitchYaw().z(), 0.0);
        if (worstArm) *worstArm = std::max(*worstArm, std::abs((s.position - Vec3(0, 0, 0.5)).norm() - d));
    }
    return roll;
}

TEST(RigidBodyMotion, PendulumOnAPivotSwingsWithItsPeriod) {
    auto m = pendulum();
    const double dt = 1e-3;
    double arm = 0;
    const auto roll = swing(*m, dt, 4.0, &arm);
    EXPECT_LT(arm, 1e-12) << "the centre of mass stays d from the pivot";
    std::vector<double> crossings;  // downward crossings of zero
    for (std::size_t i = 1; i < roll.size(); ++i)
        if (roll[i - 1] > 0 && roll[i] <= 0) crossings.push_back(dt * (i + roll[i - 1] / (roll[i - 1] - roll[i])));
    ASSERT_GE(crossings.size(), 2u);
    const double period = crossings[1] - crossings[0];
    const double expected = 2 * std::numbers::pi * std::sqrt((inertia + mass * d * d) / (mass * g * d));
    // Amplitude 2.5 deg: the pendulum's own lengthening, theta0^2 / 16, is 1.2e-4.
    EXPECT_NEAR(period / expected, 1.0, 5e-4);
}

TEST(RigidBodyMotion, PendulumStepIsSecondOrder) {
    std::vector<double> last;
    for (double dt : {0.02, 0.01, 0.005}) {
        auto m = pendulum();
        last.push_back(swing(*m, dt, 1.0).back());
    }
    const double order = std::log2(std::abs(last[0] - last[1]) / std::abs(last[1] - last[2]));
    RecordProperty("order", std::to_string(order));
    EXPECT_NEAR(order, 2.0, 0.15);
}

TEST(RigidBodyMotion, APivotWithAFreeTranslationIsRefused) {
    const Dict motion = Dict::parse(R"({"type": "rigidBody6DoF", "dof": ["roll", "heave"], "pivot": [0, 0, 0.5]})",
                                    "case.json");
    EXPECT_THROW(registry::Registry<MeshMotion>::instance().create({&body, Vec3(0, 0, -g)}, motion), InputError);
}

// A body free to slide along a line 30 deg up from x, or in a plane, under
// its weight alone: the constant projected gravity, which the midpoint rule
// integrates exactly, x = x0 + (P g) t^2 / 2; nothing leaves the line or plane.
TEST(RigidBodyMotion, ABodyOnALineOrInAPlaneSlidesUnderItsProjectedWeight) {
    const Vec3 gravity(0, 0, -g);
    for (const std::string constraint : {R"("line": [0.8660254037844386, 0, 0.5])", R"("plane": [0, 1, 1])"}) {
        SCOPED_TRACE(constraint);
        const Dict motion = Dict::parse(R"({"type": "rigidBody6DoF", "dof": [], )" + constraint + "}", "case.json");
        auto m = registry::Registry<MeshMotion>::instance().create({&body, gravity}, motion);
        const NoFlow flow;
        m->accept({}, flow, 0.0);  // the loads of the start, as a solver mode gives them
        const double dt = 0.01;
        for (int n = 0; n < 100; ++n) {
            m->predict(n * dt, dt);
            for (int k = 0; k < 50 && m->correct({}, flow) > 1e-15; ++k) {
            }
            m->accept({}, flow, (n + 1) * dt);
        }
        const Vec3 x = m->at(1.0).state.position;
        const Vec3 d = constraint.find("line") != std::string::npos ? Vec3(0.8660254037844386, 0, 0.5)
                                                                     : Vec3(0, 1, 1).normalized();
        const Mat3 P = constraint.find("line") != std::string::npos ? Mat3(d * d.transpose())
                                                                    : Mat3(Mat3::Identity() - d * d.transpose());
        EXPECT_LT((x - 0.5 * P * gravity).norm(), 1e-12);
        EXPECT_GT(x.norm(), 1.0) << "it slides";
    }
}

TEST(RigidBodyMotion, ALineWithAFreeTranslationIsRefused) {
    const Dict motion = Dict::parse(R"({"type": "rigidBody6DoF", "dof": ["heave"], "line": [1, 0, 0]})", "case.json");
    EXPECT_THROW(registry::Registry<MeshMotion>::instance().create({&body, Vec3(0, 0, -g)}, motion), InputError);
}

}  // namespace
}  // namespace numels::motion
