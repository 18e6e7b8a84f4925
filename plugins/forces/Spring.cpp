#include "Spring.hpp"

#include "registry/Registrar.hpp"

namespace numels::body {

Spring::Spring(const ForceContext&, const Dict& dict)
    : anchor_(dict.get<Vec3>("anchor")), point_(dict.get<Vec3>("point")), stiffness_(dict.get<double>("stiffness")),
      restLength_(dict.get<double>("restLength")) {
    if (!(stiffness_ >= 0)) dict.sub("stiffness").fail("expected a stiffness >= 0 [N/m]");
    if (!(restLength_ >= 0)) dict.sub("restLength").fail("expected a rest length >= 0 [m]");
}

ParamSpec Spring::parameters() {
    ParamSpec spec;
    spec.required("anchor", ParamType::vector, "m", "the fixed end, inertial coordinates")
        .optional("point", ParamType::vector, nlohmann::json::array({0, 0, 0}), "m",
                  "the body end, body axes from the centre of mass")
        .required("stiffness", ParamType::number, "N/m", "spring constant k")
        .optional("restLength", ParamType::number, 0.0, "m", "length at which the spring pulls nothing");
    return spec;
}

Wrench Spring::compute(const RigidBodyState& state, double, const FlowView&) const {
    const Vec3 arm = state.orientation * point_;
    const Vec3 d = state.position + arm - anchor_;
    const double length = d.norm();
    if (length == 0.0) return {};  // at the anchor the direction is undefined; with L0 = 0 the force is zero anyway
    return Wrench::at(-stiffness_ * (length - restLength_) * d / length, arm);
}

namespace {
const registry::Registrar<ForceModel, Spring> registerSpring{
    "spring", "linear spring from an inertial anchor to a body point", Spring::parameters()};
}

}  // namespace numels::body
