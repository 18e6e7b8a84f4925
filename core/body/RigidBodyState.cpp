#include "body/RigidBodyState.hpp"

#include <algorithm>
#include <cmath>

namespace numels::body {

Vec3 RigidBodyState::rollPitchYaw() const {
    const Mat3 R = rotation();
    // R = Rz(yaw) Ry(pitch) Rx(roll): R(2,0) = -sin(pitch).
    const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    const double roll = std::atan2(R(2, 1), R(2, 2));
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    return {roll, pitch, yaw};
}

Eigen::Quaterniond RigidBodyState::fromRollPitchYaw(const Vec3& a) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(a.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(a.y(), Vec3::UnitY()) *
                              Eigen::AngleAxisd(a.x(), Vec3::UnitX()));
}

}  // namespace numels::body
