#include "Rudder.hpp"

#include "registry/Registrar.hpp"

#include <cmath>
#include <numbers>

namespace example {

using numels::Vec3;

Rudder::Rudder(const numels::body::ForceContext&, const numels::Dict& dict)
    : point_(dict.get<Vec3>("point")), area_(dict.get<double>("area")), aspectRatio_(dict.get<double>("aspectRatio")),
      zeroLiftDrag_(dict.get<double>("zeroLiftDrag")), angle_(numels::time::TimeSeries::read(dict, "angle", "deg")) {
    if (!(area_ > 0)) dict.sub("area").fail("expected a rudder area > 0 [m2]");
    if (!(aspectRatio_ > 0)) dict.sub("aspectRatio").fail("expected an aspect ratio span^2/A > 0");
    if (!(zeroLiftDrag_ >= 0)) dict.sub("zeroLiftDrag").fail("expected a profile drag coefficient >= 0");
}

numels::ParamSpec Rudder::parameters() {
    using numels::ParamType;
    numels::ParamSpec spec;
    spec.required("point", ParamType::vector, "m", "the rudder's centre of pressure, body axes from the centre of mass")
        .required("area", ParamType::number, "m2", "the rudder's lateral area A")
        .required("aspectRatio", ParamType::number, "", "Lambda = span^2 / A; f_alpha = 6.13 Lambda / (Lambda + 2.25)")
        .optional("angle", ParamType::any, 0.0, "deg",
                  "rudder angle delta about body z (leading edge to port): a number or a time table")
        .optional("zeroLiftDrag", ParamType::number, 0.0, "", "profile drag coefficient C_D0 (on A)");
    return spec;
}

numels::body::Wrench Rudder::compute(const numels::body::RigidBodyState& state, double time,
                                     const numels::body::FlowView& flow) const {
    const Vec3 x = state.toInertial(point_);
    const Vec3 inflow = state.orientation.conjugate() * (flow.velocity(x) - state.pointVelocity(point_));
    const Vec3 inPlane(inflow.x(), inflow.y(), 0.0);  // the spanwise part makes no lift (sections are 2-D)
    const double U = inPlane.norm();
    if (U == 0.0) return {};
    const double delta = angle_(time) * std::numbers::pi / 180.0;
    const Vec3 e = inPlane / U, n(-std::sin(delta), std::cos(delta), 0.0);
    const double q = 0.5 * flow.density(x) * U * U * area_;
    const Vec3 bodyForce = q * (normalForceSlope(aspectRatio_) * e.dot(n) * n + zeroLiftDrag_ * e);
    return numels::body::Wrench::at(state.orientation * bodyForce, state.orientation * point_);
}

namespace {
const numels::registry::Registrar<numels::body::ForceModel, Rudder> registerRudder{
    "rudder", "rudder lift and drag from Fujii's normal force on the local inflow (out-of-tree example plugin)",
    Rudder::parameters()};
}

}  // namespace example
