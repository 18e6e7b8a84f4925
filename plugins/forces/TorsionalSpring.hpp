#pragma once
// force `torsionalSpring`: a linear torsional spring about an axis a (a unit
// vector, normalised on input; inertial axes, or body axes so that it turns
// with the body), restoring the body's rotation about a:
//     theta = phi . a,     M = -k (theta - theta0) a_i,     F = 0
// with phi the rotation vector of R R0^T (R the body's orientation, R0 its
// orientation at the start; numels starts every body with its axes along the
// inertial ones, R0 = I, so phi is the rotation vector of R), |phi| <= pi,
// and a_i the axis in inertial axes (a, or R a in body axes). For a rotation
// about a alone theta is the angle turned, positive by the right-hand rule
// about a; a rotation about an axis normal to a gives theta = 0. Since
// R phi = phi, theta is the same for the body and the inertial axis a; only
// the direction of the moment differs. theta lies in [-180, 180] degrees: a
// body turned past half a turn is pulled on round the shorter way.
// With `torsionalDamper` on the same axis it is the rig of a tuned liquid
// damper: a tank on a free roll DoF.
//   {"type": "torsionalSpring", "axis": [1, 0, 0], "frame": "body", "stiffness": 350, "restAngle": 0}
#include "body/ForceModel.hpp"

namespace numels::body {

class TorsionalSpring : public ForceModel {
public:
    TorsionalSpring(const ForceContext& context, const Dict& dict);
    static ParamSpec parameters();
    Wrench compute(const RigidBodyState& state, double time, const FlowView& flow) const override;
    /// theta [rad]: the rotation angle about the axis of the body's orientation (see above).
    double angle(const RigidBodyState& state) const;

private:
    Vec3 axis_;  ///< unit vector, in the axes of `frame`
    bool bodyFrame_;
    double stiffness_;  ///< N m/rad
    double restAngle_;  ///< rad
};

/// The rotation vector phi (axis times angle [rad], |phi| <= pi) of a unit quaternion.
Vec3 rotationVector(const Eigen::Quaterniond& q);

/// The unit vector of `key` (a nonzero 3-vector); fails at the key otherwise.
Vec3 unitAxis(const Dict& dict, const std::string& key);

}  // namespace numels::body
