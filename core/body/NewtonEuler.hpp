#pragma once
// The Newton–Euler equations of a rigid body with some degrees of freedom
// free (Dof.hpp), the others held:
//     m dv/dt = F                          (inertial axes)
//     I dw/dt + w x (I w) = M_b            (body axes, about the centre of mass)
// with I the inertia tensor in body axes, w the angular velocity in body axes
// and w x (I w) the gyroscopic term. A free set is taken in the inertial or
// the body frame (the body's `dofFrame`: a towed hull's heave and pitch are
// usually inertial, a manoeuvring ship's surge, sway and yaw body axes); the
// equations are solved in the subspace of the free directions, so a held
// direction's acceleration is exactly zero whatever the loads.
#include "Export.hpp"
#include "body/Dof.hpp"
#include "body/MassProperties.hpp"
#include "body/RigidBodyState.hpp"

#include <optional>

namespace numels::body {

enum class DofFrame { inertial, body };

class NUMELS_API NewtonEuler {
public:
    /// `translationSpace`, if given, confines the translations to a subspace
    /// of inertial axes instead of the DoF set's (a line d d^T, a plane
    /// 1 - n n^T); the set's translations must then be empty.
    NewtonEuler(MassProperties mass, DofMask free, DofFrame frame, std::optional<Mat3> translationSpace = std::nullopt);

    const MassProperties& mass() const { return mass_; }
    const DofMask& free() const { return free_; }
    DofFrame frame() const { return frame_; }

    /// Projector onto the free translations, in inertial axes, for the body
    /// orientation R (body to inertial).
    Mat3 translationProjector(const Mat3& R) const;
    /// Projector onto the free rotations, in body axes.
    Mat3 rotationProjector(const Mat3& R) const;

    /// dv/dt of the free translations under the inertial force F.
    Vec3 acceleration(const RigidBodyState& s, const Vec3& force) const;
    /// dw/dt (body axes) of the free rotations under the inertial moment M.
    Vec3 angularAcceleration(const RigidBodyState& s, const Vec3& moment) const;

private:
    MassProperties mass_;
    DofMask free_;
    DofFrame frame_;
    std::optional<Mat3> translationSpace_;
};

}  // namespace numels::body
