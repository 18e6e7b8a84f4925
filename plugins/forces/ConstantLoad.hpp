#pragma once
// force `constantForce` and `constantMoment`: a load that stays the same in
// the frame it is given in, inertial or body axes (a body-axis force turns
// with the body, as a towline's pull does not). The force may act at a body
// point; a moment is about the centre of mass.
//   {"type": "constantForce", "force": [0, 0, -500], "frame": "inertial", "point": [1, 0, 0]}
//   {"type": "constantMoment", "moment": [0, 20, 0], "frame": "body"}
#include "body/ForceModel.hpp"

namespace numels::body {

class ConstantForce : public ForceModel {
public:
    ConstantForce(const ForceContext& context, const Dict& dict);
    static ParamSpec parameters();
    Wrench compute(const RigidBodyState& state, double time, const FlowView& flow) const override;

private:
    Vec3 force_, point_;
    bool bodyFrame_;
};

class ConstantMoment : public ForceModel {
public:
    ConstantMoment(const ForceContext& context, const Dict& dict);
    static ParamSpec parameters();
    Wrench compute(const RigidBodyState& state, double time, const FlowView& flow) const override;

private:
    Vec3 moment_;
    bool bodyFrame_;
};

}  // namespace numels::body
