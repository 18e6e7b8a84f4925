#include "Damper.hpp"

#include "registry/Registrar.hpp"

namespace numels::body {

Damper::Damper(const ForceContext&, const Dict& dict) : point_(dict.get<Vec3>("point")), damping_(dict.get<double>("damping")) {
    if (!(damping_ >= 0)) dict.sub("damping").fail("expected a damping coefficient >= 0 [N s/m]");
}

ParamSpec Damper::parameters() {
    ParamSpec spec;
    spec.optional("point", ParamType::vector, nlohmann::json::array({0, 0, 0}), "m",
                  "where it acts, body axes from the centre of mass")
        .required("damping", ParamType::number, "N s/m", "damping coefficient c");
    return spec;
}

Wrench Damper::compute(const RigidBodyState& state, double, const FlowView&) const {
    return Wrench::at(-damping_ * state.pointVelocity(point_), state.orientation * point_);
}

namespace {
const registry::Registrar<ForceModel, Damper> registerDamper{
    "damper", "linear damper on the velocity of a body point", Damper::parameters()};
}

}  // namespace numels::body
