#pragma once
// The state of a rigid body: the inertial position of its centre of mass,
// its orientation (the unit quaternion that turns body axes into inertial
// ones), the inertial velocity of the centre of mass and the angular velocity
// in body axes (where Euler's equations are simplest: the inertia tensor
// there is constant). Body axes: x to the bow, y to port, z up, origin at the
// centre of mass (DESIGN.md §5).
#include "Export.hpp"
#include "Types.hpp"

namespace numels::body {

struct NUMELS_API RigidBodyState {
    Vec3 position = Vec3::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    Vec3 velocity = Vec3::Zero();
    Vec3 angularVelocity = Vec3::Zero();  ///< body axes [rad/s]

    /// Body axes to inertial axes.
    Mat3 rotation() const { return orientation.toRotationMatrix(); }
    /// A body-fixed point (body axes, from the centre of mass) in inertial coordinates.
    Vec3 toInertial(const Vec3& bodyPoint) const { return position + orientation * bodyPoint; }
    /// The inertial velocity of a body-fixed point.
    Vec3 pointVelocity(const Vec3& bodyPoint) const {
        return velocity + orientation * angularVelocity.cross(bodyPoint);
    }
    /// The angular velocity in inertial axes.
    Vec3 inertialAngularVelocity() const { return orientation * angularVelocity; }
    /// Roll, pitch and yaw [rad]: the orientation as yaw about z, then pitch
    /// about the new y, then roll about the newest x (the naval z-y'-x''
    /// sequence); pitch in [-pi/2, pi/2].
    Vec3 rollPitchYaw() const;
    /// The orientation of roll, pitch and yaw [rad] in that sequence.
    static Eigen::Quaterniond fromRollPitchYaw(const Vec3& rollPitchYaw);
};

}  // namespace numels::body
