#pragma once
// One time step of the Newton–Euler equations (NewtonEuler.hpp), second order:
// the implicit midpoint rule. With the loads W0 at t and W1 at t + dt
//     v1 = v0 + dt P (F0 + F1) / (2 m),      x1 = x0 + dt (v0 + v1) / 2
//     I (w1 - w0) / dt = M_b - wm x (I wm),  wm = (w0 + w1) / 2,
//     M_b = (R0^T M0 + R1^T M1) / 2,         q1 = q0 exp(dt wm)
// (Crank–Nicolson for the translation; for the rotation the rule keeps the
// kinetic energy and the magnitude of the angular momentum of a torque-free
// body exactly, both being quadratic in w). The angular equation is solved by
// Newton's method to round-off. W1 depends on the state at t + dt: a coupled
// step calls advance() in each coupling iteration with its latest estimate of
// W1, and the fixed point of those iterations is the implicit step.
#include "Export.hpp"
#include "body/NewtonEuler.hpp"
#include "body/Wrench.hpp"

namespace numels::body {

class NUMELS_API TimeIntegrator {
public:
    explicit TimeIntegrator(NewtonEuler dynamics) : dynamics_(std::move(dynamics)) {}

    /// The state at t + dt from `old` at t, the loads at t and the loads at t + dt.
    RigidBodyState advance(const RigidBodyState& old, const Wrench& oldLoads, const Wrench& newLoads,
                           double dt) const;
    /// The pose at t + dt of the same rule for given velocities at t + dt
    /// (v1 inertial, w1 body axes): what a relaxed coupling iterate places.
    RigidBodyState withVelocities(const RigidBodyState& old, const Vec3& v1, const Vec3& w1, double dt) const;
    const NewtonEuler& dynamics() const { return dynamics_; }

private:
    NewtonEuler dynamics_;
};

}  // namespace numels::body
