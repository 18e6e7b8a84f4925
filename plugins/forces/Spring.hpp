#pragma once
// force `spring`: a linear spring from an inertial anchor to a body-fixed
// point, stiffness k and rest length L0:
//     d = x_point - anchor,   F = -k (|d| - L0) d / |d|
// acting at the point (so it also turns the body). A mooring line or the
// restoring rig of a forced-motion test.
//   {"type": "spring", "anchor": [0, 0, -1], "point": [0, 0, 0], "stiffness": 500, "restLength": 0.8}
#include "body/ForceModel.hpp"

namespace numels::body {

class Spring : public ForceModel {
public:
    Spring(const ForceContext& context, const Dict& dict);
    static ParamSpec parameters();
    Wrench compute(const RigidBodyState& state, double time, const FlowView& flow) const override;

private:
    Vec3 anchor_, point_;
    double stiffness_, restLength_;
};

}  // namespace numels::body
