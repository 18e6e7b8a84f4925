#pragma once
// rudder: the lift and drag of a spade rudder, an example of a third-party
// force model built outside the numels tree (family force).
//
// Geometry: the rudder's centre of pressure is the body point p (body axes
// from the centre of mass); its span is along body z, and at angle delta = 0
// its chord is along body x. A positive delta turns it about +z (leading
// edge to port, trailing edge to starboard): going ahead, a positive angle
// pushes the stern to port and turns the bow to starboard. delta [deg] is a
// number or a time table (time/TimeSeries.hpp).
//
// Inflow: the fluid velocity at the rudder relative to the rudder,
//     V = u(x_p) - v_p,    x_p = x + R p,    v_p = v + R (w x p)
// (u from FlowView::velocity at x_p, v_p = RigidBodyState::pointVelocity), in
// body axes V_b = R^T V; only its part in the plane of the rudder's sections
// (normal to the span), V_s = (V_b,x, V_b,y, 0), speed U = |V_s|, direction
// e = V_s / U, counts. The density rho is FlowView::density at x_p. With the
// rudder's normal n = (-sin delta, cos delta, 0) the angle of attack alpha
// between the inflow and the chord line is sin alpha = e . n (|alpha| <= 90
// degrees; flow from astern meets the same flat plate).
//
// Force: Fujii's normal force (Fujii & Tsuda 1961; the rudder force of the
// MMG standard method, Yasukawa & Yoshimura 2015, J. Mar. Sci. Technol. 20)
//     F_N = 1/2 rho A U^2 f_alpha sin alpha,   f_alpha = 6.13 Lambda / (Lambda + 2.25)
// along n, with A the area and Lambda the aspect ratio (span^2 / A), plus a
// profile drag 1/2 rho A U^2 C_D0 along e. Split into lift L (normal to the
// inflow, in the plane of the sections, towards the side the flow pushes the
// rudder) and drag D (along the inflow):
//     C_L = f_alpha sin alpha cos alpha,   C_D = C_D0 + f_alpha sin^2 alpha
//     F_b = 1/2 rho A U^2 (f_alpha (e . n) n + C_D0 e),   F = R F_b,   M = (R p) x F.
// No stall: the sine keeps the force bounded at any angle, but above some
// 35 degrees a real rudder's lift falls.
//   "plugins": ["libnumels_rudder.so"],
//   "bodies": [{..., "forces": [{"type": "rudder", "point": [-40, 0, -2], "area": 2.0, "aspectRatio": 1.5,
//                                "angle": {"table": [[0, 0], [10, 35]]}, "zeroLiftDrag": 0.01}]}]
#include "body/ForceModel.hpp"
#include "time/TimeSeries.hpp"

namespace example {

class Rudder : public numels::body::ForceModel {
public:
    Rudder(const numels::body::ForceContext& context, const numels::Dict& dict);
    static numels::ParamSpec parameters();
    numels::body::Wrench compute(const numels::body::RigidBodyState& state, double time,
                                 const numels::body::FlowView& flow) const override;
    /// f_alpha = 6.13 Lambda / (Lambda + 2.25): the slope of the normal-force coefficient [1/rad].
    static double normalForceSlope(double aspectRatio) { return 6.13 * aspectRatio / (aspectRatio + 2.25); }

private:
    numels::Vec3 point_;  ///< body axes, from the centre of mass
    double area_, aspectRatio_, zeroLiftDrag_;
    numels::time::TimeSeries angle_;  ///< degrees
};

}  // namespace example
