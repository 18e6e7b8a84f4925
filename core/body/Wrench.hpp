#pragma once
// A force and its moment about the centre of mass, both in inertial axes:
// what the flow, the weight and every force model give a body, summed.
#include "Types.hpp"

namespace numels::body {

struct Wrench {
    Vec3 force = Vec3::Zero();   ///< [N]
    Vec3 moment = Vec3::Zero();  ///< about the centre of mass [N m]

    Wrench& operator+=(const Wrench& w) {
        force += w.force;
        moment += w.moment;
        return *this;
    }
    /// A force at an inertial point `arm` from the centre of mass.
    static Wrench at(const Vec3& force, const Vec3& arm) { return {force, arm.cross(force)}; }
};

}  // namespace numels::body
