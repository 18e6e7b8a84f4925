#include "ConstantLoad.hpp"

#include "registry/Registrar.hpp"

namespace numels::body {

namespace {
const std::vector<std::string> frames{"inertial", "body"};
}

ConstantForce::ConstantForce(const ForceContext&, const Dict& dict)
    : force_(dict.get<Vec3>("force")), point_(dict.get<Vec3>("point")), bodyFrame_(dict.get<std::string>("frame") == "body") {}

ParamSpec ConstantForce::parameters() {
    ParamSpec spec;
    spec.required("force", ParamType::vector, "N", "the force, in the axes of `frame`")
        .choice("frame", frames, "inertial", "axes of the force: inertial, or body (it turns with the body)")
        .optional("point", ParamType::vector, nlohmann::json::array({0, 0, 0}), "m",
                  "where it acts, body axes from the centre of mass");
    return spec;
}

Wrench ConstantForce::compute(const RigidBodyState& state, double, const FlowView&) const {
    return Wrench::at(bodyFrame_ ? Vec3(state.orientation * force_) : force_, state.orientation * point_);
}

ConstantMoment::ConstantMoment(const ForceContext&, const Dict& dict)
    : moment_(dict.get<Vec3>("moment")), bodyFrame_(dict.get<std::string>("frame") == "body") {}

ParamSpec ConstantMoment::parameters() {
    ParamSpec spec;
    spec.required("moment", ParamType::vector, "N m", "the moment about the centre of mass, in the axes of `frame`")
        .choice("frame", frames, "inertial", "axes of the moment: inertial, or body (it turns with the body)");
    return spec;
}

Wrench ConstantMoment::compute(const RigidBodyState& state, double, const FlowView&) const {
    return {Vec3::Zero(), bodyFrame_ ? Vec3(state.orientation * moment_) : moment_};
}

namespace {
const registry::Registrar<ForceModel, ConstantForce> registerConstantForce{
    "constantForce", "a force fixed in inertial or body axes, at a body point", ConstantForce::parameters()};
const registry::Registrar<ForceModel, ConstantMoment> registerConstantMoment{
    "constantMoment", "a moment fixed in inertial or body axes", ConstantMoment::parameters()};
}  // namespace

}  // namespace numels::body
