#include "TorsionalDamper.hpp"

#include "TorsionalSpring.hpp"
#include "registry/Registrar.hpp"

namespace numels::body {

TorsionalDamper::TorsionalDamper(const ForceContext&, const Dict& dict)
    : axis_(unitAxis(dict, "axis")), bodyFrame_(dict.get<std::string>("frame") == "body"),
      damping_(dict.get<double>("damping")) {
    if (!(damping_ >= 0)) dict.sub("damping").fail("expected a torsional damping coefficient >= 0 [N m s/rad]");
}

ParamSpec TorsionalDamper::parameters() {
    ParamSpec spec;
    spec.required("axis", ParamType::vector, "", "the axis a of the damper (normalised), in the axes of `frame`")
        .choice("frame", {"inertial", "body"}, "inertial", "axes of the axis: inertial, or body (it turns with the body)")
        .required("damping", ParamType::number, "N m s/rad", "torsional damping c: M = -c (w . a) a, w inertial");
    return spec;
}

Wrench TorsionalDamper::compute(const RigidBodyState& state, double, const FlowView&) const {
    const Vec3 a = bodyFrame_ ? Vec3(state.orientation * axis_) : axis_;
    return {Vec3::Zero(), -damping_ * state.inertialAngularVelocity().dot(a) * a};
}

namespace {
const registry::Registrar<ForceModel, TorsionalDamper> registerTorsionalDamper{
    "torsionalDamper", "linear torsional damper on the angular velocity about an axis", TorsionalDamper::parameters()};
}

}  // namespace numels::body
