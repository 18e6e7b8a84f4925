#include "body/NewtonEuler.hpp"

#include <Eigen/LU>

namespace numels::body {

namespace {

// The projector onto the span of the flagged axes of `axes` (columns, orthonormal).
Mat3 projector(const std::array<bool, 3>& flags, const Mat3& axes) {
    Mat3 P = Mat3::Zero();
    for (int k = 0; k < 3; ++k)
        if (flags[static_cast<std::size_t>(k)]) P += axes.col(k) * axes.col(k).transpose();
    return P;
}

}  // namespace

NewtonEuler::NewtonEuler(MassProperties mass, DofMask free, DofFrame frame, std::optional<Mat3> translationSpace)
    : mass_(std::move(mass)), free_(free), frame_(frame), translationSpace_(std::move(translationSpace)) {}

Mat3 NewtonEuler::translationProjector(const Mat3& R) const {
    if (translationSpace_) return *translationSpace_;
    return projector(free_.translations(), frame_ == DofFrame::inertial ? Mat3::Identity() : R);
}

Mat3 NewtonEuler::rotationProjector(const Mat3& R) const {
    // Body axes are the identity in body coordinates; inertial axes there are R^T.
    return projector(free_.rotations(), frame_ == DofFrame::body ? Mat3::Identity() : Mat3(R.transpose()));
}

Vec3 NewtonEuler::acceleration(const RigidBodyState& s, const Vec3& force) const {
    return translationProjector(s.rotation()) * force / mass_.mass;
}

Vec3 NewtonEuler::angularAcceleration(const RigidBodyState& s, const Vec3& moment) const {
    const Mat3 R = s.rotation();
    const Mat3 P = rotationProjector(R);
    const Vec3& w = s.angularVelocity;
    const Vec3 rhs = R.transpose() * moment - w.cross(mass_.inertia * w);
    // (P I P + (1 - P)) a = P rhs: the free block of I, identity on the held one.
    const Mat3 A = P * mass_.inertia * P + (Mat3::Identity() - P);
    return P * A.lu().solve(P * rhs);
}

}  // namespace numels::body
