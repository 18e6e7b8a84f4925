#pragma once
// force `damper`: a linear damper on the inertial velocity of a body-fixed
// point, F = -c v_point (v_point = v + w x r), acting at the point; the
// dissipation of a test rig or a crude roll damping when placed off the axis.
//   {"type": "damper", "point": [0, 0, 0], "damping": 120}
#include "body/ForceModel.hpp"

namespace numels::body {

class Damper : public ForceModel {
public:
    Damper(const ForceContext& context, const Dict& dict);
    static ParamSpec parameters();
    Wrench compute(const RigidBodyState& state, double time, const FlowView& flow) const override;

private:
    Vec3 point_;
    double damping_;
};

}  // namespace numels::body
