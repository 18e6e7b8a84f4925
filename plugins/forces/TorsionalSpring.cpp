#include "TorsionalSpring.hpp"

#include "registry/Registrar.hpp"

#include <cmath>
#include <numbers>

namespace numels::body {

namespace {
constexpr double degree = std::numbers::pi / 180.0;
}

Vec3 rotationVector(const Eigen::Quaterniond& q) {
    // q and -q are the same rotation: take w >= 0, so that the angle 2 atan2(|v|, w) is in [0, pi].
    const double sign = q.w() < 0 ? -1.0 : 1.0;
    const Vec3 v = sign * q.vec();
    const double w = sign * q.w();
    const double n = v.norm();
    // angle / sin(angle / 2) -> 2 / w as n -> 0: no division by a vanishing n near the identity.
    if (n < 1e-12) return (2.0 / w) * v;
    return (2.0 * std::atan2(n, w) / n) * v;
}

Vec3 unitAxis(const Dict& dict, const std::string& key) {
    const Vec3 a = dict.get<Vec3>(key);
    if (!(a.norm() > 0) || !std::isfinite(a.norm()))
        dict.sub(key).fail("expected a nonzero axis vector, found " + Dict::show(dict.sub(key).json()));
    return a.normalized();
}

TorsionalSpring::TorsionalSpring(const ForceContext&, const Dict& dict)
    : axis_(unitAxis(dict, "axis")), bodyFrame_(dict.get<std::string>("frame") == "body"),
      stiffness_(dict.get<double>("stiffness")), restAngle_(degree * dict.get<double>("restAngle")) {
    if (!(stiffness_ >= 0)) dict.sub("stiffness").fail("expected a torsional stiffness >= 0 [N m/rad]");
}

ParamSpec TorsionalSpring::parameters() {
    ParamSpec spec;
    spec.required("axis", ParamType::vector, "", "the axis a of the spring (normalised), in the axes of `frame`")
        .choice("frame", {"inertial", "body"}, "inertial", "axes of the axis: inertial, or body (it turns with the body)")
        .required("stiffness", ParamType::number, "N m/rad", "torsional stiffness k: M = -k (theta - theta0) a")
        .optional("restAngle", ParamType::number, 0.0, "deg",
                  "theta0: the angle about the axis, from the start orientation, at which the spring turns nothing");
    return spec;
}

double TorsionalSpring::angle(const RigidBodyState& state) const {
    // The rotation vector is its own rotation's axis, so phi . (R a) = phi . a: one formula for both frames.
    return rotationVector(state.orientation).dot(axis_);
}

Wrench TorsionalSpring::compute(const RigidBodyState& state, double, const FlowView&) const {
    const Vec3 a = bodyFrame_ ? Vec3(state.orientation * axis_) : axis_;
    return {Vec3::Zero(), -stiffness_ * (angle(state) - restAngle_) * a};
}

namespace {
const registry::Registrar<ForceModel, TorsionalSpring> registerTorsionalSpring{
    "torsionalSpring", "linear torsional spring on the body's rotation about an axis, from its start orientation",
    TorsionalSpring::parameters()};
}

}  // namespace numels::body
