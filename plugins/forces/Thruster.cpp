#include "Thruster.hpp"

#include "registry/Registrar.hpp"

#include <cmath>
#include <numbers>

namespace numels::body {

Thruster::Thruster(const ForceContext&, const Dict& dict)
    : point_(dict.get<Vec3>("point")), thrust_(time::TimeSeries::read(dict, "thrust", "N")),
      angle_(time::TimeSeries::read(dict, "angle", "deg")) {}

ParamSpec Thruster::parameters() {
    ParamSpec spec;
    spec.required("point", ParamType::vector, "m", "where the thrust acts, body axes from the centre of mass")
        .required("thrust", ParamType::any, "N", "thrust T: a number or a time table {table, interpolation}")
        .optional("angle", ParamType::any, 0.0, "deg",
                  "angle a from body x towards body y: a number or a time table");
    return spec;
}

Wrench Thruster::compute(const RigidBodyState& state, double time, const FlowView&) const {
    const double T = thrust_(time), a = angle_(time) * std::numbers::pi / 180.0;
    const Vec3 force = state.orientation * Vec3(T * std::cos(a), T * std::sin(a), 0.0);
    return Wrench::at(force, state.orientation * point_);
}

namespace {
const registry::Registrar<ForceModel, Thruster> registerThruster{
    "thruster", "thrust T at angle a in the body x-y plane at a body point; T, a constant or time tables",
    Thruster::parameters()};
}

}  // namespace numels::body
