#pragma once
// force `torsionalDamper`: a linear torsional damper about an axis a (a unit
// vector, normalised on input; inertial axes, or body axes so that it turns
// with the body) on the body's inertial angular velocity w_i = R w:
//     M = -c (w_i . a_i) a_i,     F = 0
// with a_i the axis in inertial axes (a, or R a in body axes). Only the
// rotation rate about a is damped. With `torsionalSpring` on the same axis
// it is the rig of a tuned liquid damper: a tank on a free roll DoF.
//   {"type": "torsionalDamper", "axis": [1, 0, 0], "frame": "body", "damping": 4.5}
#include "body/ForceModel.hpp"

namespace numels::body {

class TorsionalDamper : public ForceModel {
public:
    TorsionalDamper(const ForceContext& context, const Dict& dict);
    static ParamSpec parameters();
    Wrench compute(const RigidBodyState& state, double time, const FlowView& flow) const override;

private:
    Vec3 axis_;  ///< unit vector, in the axes of `frame`
    bool bodyFrame_;
    double damping_;  ///< N m s/rad
};

}  // namespace numels::body
