#pragma once
// force `thruster`: a thrust T at angle a in the body x-y plane, applied at a
// body-fixed point r (REFERENCE.md, the catamaran's water jets):
//     T_body = (T cos a, T sin a, 0),   F = R T_body,   M = (R r) x F
// with R the body orientation. T and a are constants or time tables (step or
// linear), so the paper's thrust schedule (15 kN from 0 s, 25 kN from 47 s,
// ...) is one key.
//   {"type": "thruster", "point": [-4.5, 1.5, 0.25], "thrust": 14500, "angle": 10}
//   {"type": "thruster", "point": [-4.5, 0, 0.25], "angle": 0,
//    "thrust": {"table": [[0, 15000], [47, 25000], [90.5, 30000]], "interpolation": "step"}}
#include "body/ForceModel.hpp"
#include "time/TimeSeries.hpp"

namespace numels::body {

class Thruster : public ForceModel {
public:
    Thruster(const ForceContext& context, const Dict& dict);
    static ParamSpec parameters();
    Wrench compute(const RigidBodyState& state, double time, const FlowView& flow) const override;

private:
    Vec3 point_;
    time::TimeSeries thrust_;
    time::TimeSeries angle_;  ///< degrees
};

}  // namespace numels::body
