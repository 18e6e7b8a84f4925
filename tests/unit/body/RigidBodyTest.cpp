// Rigid-body dynamics in vacuum: exact free fall, held DoF exactly still, a
// spring-mass body and a torque-free spinning top against their analytic
// behaviour with the integrator's second order, and the frames of the DoF.
#include "body/TimeIntegrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace numels::body {
namespace {

TimeIntegrator integrator(const Mat3& inertia, DofMask free, DofFrame frame = DofFrame::inertial, double mass = 2.0) {
    return TimeIntegrator(NewtonEuler(MassProperties{mass, inertia}, free, frame));
}

// Strongly coupled steps: the loads at t + dt from the state at t + dt, iterated to the fixed point.
RigidBodyState run(const TimeIntegrator& ti, RigidBodyState s, const std::function<Wrench(const RigidBodyState&)>& loads,
                   double dt, int steps) {
    for (int n = 0; n < steps; ++n) {
        const Wrench w0 = loads(s);
        RigidBodyState next = ti.advance(s, w0, w0, dt);
        for (int it = 0; it < 100; ++it) {
            const RigidBodyState again = ti.advance(s, w0, loads(next), dt);
            const double change = (again.position - next.position).norm() + (again.velocity - next.velocity).norm() +
                                  (again.angularVelocity - next.angularVelocity).norm();
            next = again;
            if (change < 1e-15) break;
        }
        s = next;
    }
    return s;
}

TEST(TimeIntegrator, FreeFallIsExactAndHeldDofStayExactlyZero) {
    const auto ti = integrator(Vec3(1, 2, 3).asDiagonal(), DofMask().set(Dof::heave));
    RigidBodyState s;
    s.velocity = Vec3(0, 0, 1.5);
    // Weight plus a sideways push and a twist that a heave-only body must not feel.
    const auto loads = [](const RigidBodyState&) { return Wrench{Vec3(3.0, -1.0, -2.0 * 9.81), Vec3(0.5, 1.0, -2.0)}; };
    const double dt = 0.01;
    const auto end = run(ti, s, loads, dt, 100);
    const double t = 1.0;
    EXPECT_NEAR(end.position.z(), 1.5 * t - 0.5 * 9.81 * t * t, 1e-12);
    EXPECT_NEAR(end.velocity.z(), 1.5 - 9.81 * t, 1e-12);
    EXPECT_EQ(end.position.x(), 0.0);
    EXPECT_EQ(end.position.y(), 0.0);
    EXPECT_EQ(end.velocity.x(), 0.0);
    EXPECT_EQ(end.angularVelocity, Vec3::Zero());
    EXPECT_EQ(end.orientation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
}

// Heave on a spring k from rest at z = a: z = a cos(sqrt(k/m) t).
double springError(double dt) {
    const double m = 2.0, k = 50.0, a = 0.1, T = 1.3;
    const auto ti = integrator(Mat3::Identity(), DofMask().set(Dof::heave), DofFrame::inertial, m);
    RigidBodyState s;
    s.position.z() = a;
    const auto loads = [k](const RigidBodyState& b) { return Wrench{Vec3(0, 0, -k * b.position.z()), Vec3::Zero()}; };
    const auto end = run(ti, s, loads, dt, static_cast<int>(std::lround(T / dt)));
    return std::abs(end.position.z() - a * std::cos(std::sqrt(k / m) * T));
}

TEST(TimeIntegrator, SpringMassConvergesAtSecondOrder) {
    const double e1 = springError(0.01), e2 = springError(0.005), e3 = springError(0.0025);
    EXPECT_LT(e1, 2e-4);
    EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.05);
    EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.05);
}

// A torque-free asymmetric top, spinning near its unstable middle axis so
// that the motion is far from a steady spin.
struct TopResult {
    double energyChange, momentumMagnitudeChange, momentumDirectionError;
};

TopResult spinTop(double dt) {
    const Mat3 I = Vec3(1.0, 2.0, 3.0).asDiagonal();
    const auto ti = integrator(I, DofMask::all());
    RigidBodyState s;
    s.angularVelocity = Vec3(0.1, 2.0, 0.3);
    const Vec3 L0 = s.rotation() * I * s.angularVelocity;
    const double E0 = 0.5 * s.angularVelocity.dot(I * s.angularVelocity);
    const auto none = [](const RigidBodyState&) { return Wrench{}; };
    const auto end = run(ti, s, none, dt, static_cast<int>(std::lround(4.0 / dt)));
    const Vec3 L = end.rotation() * I * end.angularVelocity;
    return {std::abs(0.5 * end.angularVelocity.dot(I * end.angularVelocity) - E0) / E0,
            std::abs(L.norm() - L0.norm()) / L0.norm(), (L - L0).norm() / L0.norm()};
}

TEST(TimeIntegrator, TorqueFreeTopKeepsEnergyAndAngularMomentum) {
    const auto a = spinTop(0.01), b = spinTop(0.005);
    // Quadratic invariants of the body-frame equations: kept to round-off.
    EXPECT_LT(a.energyChange, 1e-12);
    EXPECT_LT(a.momentumMagnitudeChange, 1e-12);
    // The inertial direction of L through the orientation update: second order.
    EXPECT_LT(a.momentumDirectionError, 1e-2);
    EXPECT_NEAR(std::log2(a.momentumDirectionError / b.momentumDirectionError), 2.0, 0.15);
}

TEST(TimeIntegrator, HeaveInInertialOrBodyFrameOfAPitchedBody) {
    RigidBodyState s;
    s.orientation = RigidBodyState::fromRollPitchYaw(Vec3(0, 10.0 * std::numbers::pi / 180, 0));
    const auto push = [](const RigidBodyState&) { return Wrench{Vec3(0, 0, 4.0), Vec3::Zero()}; };
    const auto inertial = run(integrator(Mat3::Identity(), DofMask().set(Dof::heave)), s, push, 0.01, 10);
    EXPECT_EQ(inertial.position.x(), 0.0);
    EXPECT_GT(inertial.position.z(), 0.0);
    // Body heave is along the pitched body's z axis (x component -sin(10 deg) of it... sign by R).
    const auto body = run(integrator(Mat3::Identity(), DofMask().set(Dof::heave), DofFrame::body), s, push, 0.01, 10);
    const Vec3 axis = s.rotation().col(2);
    EXPECT_NEAR(body.position.normalized().dot(axis), 1.0, 1e-12);
    EXPECT_NEAR(body.position.norm(), inertial.position.z() * axis.z(), 1e-12);
}

TEST(TimeIntegrator, PitchOnlyBodyTurnsAboutYAlone) {
    const Mat3 I = (Mat3() << 2, 0, 0.3, 0, 3, 0, 0.3, 0, 4).finished();  // a product of inertia in x-z
    const auto ti = integrator(I, DofMask().set(Dof::pitch));
    const auto moments = [](const RigidBodyState&) { return Wrench{Vec3::Zero(), Vec3(1.0, 0.6, -0.5)}; };
    const auto end = run(ti, RigidBodyState{}, moments, 0.01, 100);
    const Vec3 rpy = end.rollPitchYaw();
    EXPECT_NEAR(rpy.x(), 0.0, 1e-14);
    EXPECT_NEAR(rpy.z(), 0.0, 1e-14);
    EXPECT_NEAR(rpy.y(), 0.5 * 0.6 / 3.0, 1e-12);  // theta = M t^2 / (2 I_yy), t = 1
}

TEST(RigidBodyState, RollPitchYawRoundTrip) {
    const Vec3 a(0.3, -0.7, 2.1);
    RigidBodyState s;
    s.orientation = RigidBodyState::fromRollPitchYaw(a);
    EXPECT_LT((s.rollPitchYaw() - a).norm(), 1e-14);
    // Yaw alone turns the bow (body x) towards inertial y.
    s.orientation = RigidBodyState::fromRollPitchYaw(Vec3(0, 0, std::numbers::pi / 2));
    EXPECT_LT((s.toInertial(Vec3::UnitX()) - Vec3::UnitY()).norm(), 1e-15);
}

}  // namespace
}  // namespace numels::body
