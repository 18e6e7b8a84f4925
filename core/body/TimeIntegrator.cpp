#include "body/TimeIntegrator.hpp"

#include <Eigen/LU>

#include <cmath>

namespace numels::body {

namespace {

Mat3 cross(const Vec3& a) {
    Mat3 m;
    m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
    return m;
}

// exp of a rotation vector (body axes) as a quaternion.
Eigen::Quaterniond rotationBy(const Vec3& angle) {
    const double theta = angle.norm();
    if (theta < 1e-300) return Eigen::Quaterniond::Identity();
    return Eigen::Quaterniond(Eigen::AngleAxisd(theta, angle / theta));
}

}  // namespace

RigidBodyState TimeIntegrator::advance(const RigidBodyState& old, const Wrench& oldLoads, const Wrench& newLoads,
                                       double dt) const {
    const MassProperties& m = dynamics_.mass();
    const Mat3 R0 = old.rotation();
    // The free directions of the step: taken at t (a single free axis, the
    // usual case, is the same at t + dt).
    const Mat3 Pt = dynamics_.translationProjector(R0);
    const Mat3 Pr = dynamics_.rotationProjector(R0);
    const Mat3 held = Mat3::Identity() - Pr;

    RigidBodyState s = old;
    s.velocity = Pt * old.velocity + dt * Pt * (oldLoads.force + newLoads.force) / (2.0 * m.mass);

    // Newton on G(w1) = Pr [I (w1 - w0)/dt + wm x I wm - Mb] + (1 - Pr) w1 = 0.
    const Vec3 M0 = R0.transpose() * oldLoads.moment;
    const Vec3 w0 = Pr * old.angularVelocity;
    Vec3 w1 = w0;
    for (int it = 0; it < 50; ++it) {
        const Vec3 wm = 0.5 * (w0 + w1);
        const Mat3 R1 = (old.orientation * rotationBy(dt * wm)).toRotationMatrix();
        const Vec3 Mb = 0.5 * (M0 + R1.transpose() * newLoads.moment);
        const Vec3 G = Pr * (m.inertia * (w1 - w0) / dt + wm.cross(m.inertia * wm) - Mb) + held * w1;
        const Mat3 J = Pr * (m.inertia / dt + 0.5 * (cross(wm) * m.inertia - cross(m.inertia * wm))) + held;
        const Vec3 step = J.lu().solve(G);
        w1 -= step;
        if (step.norm() <= 1e-15 * (1.0 + w1.norm())) break;
    }
    return withVelocities(old, s.velocity, w1, dt);
}

RigidBodyState TimeIntegrator::withVelocities(const RigidBodyState& old, const Vec3& v1, const Vec3& w1,
                                              double dt) const {
    const Mat3 R0 = old.rotation();
    const Vec3 v0 = dynamics_.translationProjector(R0) * old.velocity;
    const Vec3 w0 = dynamics_.rotationProjector(R0) * old.angularVelocity;
    RigidBodyState s;
    s.velocity = v1;
    s.position = old.position + 0.5 * dt * (v0 + v1);
    s.angularVelocity = w1;
    s.orientation = (old.orientation * rotationBy(dt * 0.5 * (w0 + w1))).normalized();
    return s;
}

}  // namespace numels::body
