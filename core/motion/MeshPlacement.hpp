#pragma once
// Where a body-attached mesh is at one instant (DESIGN.md §2). The mesh keeps
// the coordinates it was built with (mesh coordinates: the inertial ones at
// the start); its geometry, and every coefficient and cache made from it,
// stays valid while it moves. A placement maps mesh coordinates to inertial
// ones, x = p + R (x_m - c), with p and R the state of the mesh's reference
// point c (the centre of rotation, in mesh coordinates). The flow is solved
// in mesh coordinates: velocities are the inertial (absolute) velocities in
// mesh components, gravity and every inertial vector a boundary condition
// states are turned into them, and convection uses the flux relative to the
// grid, whose velocity at x_m is R^T V + omega_m x (x_m - c).
#include "Types.hpp"
#include "body/RigidBodyState.hpp"
#include "mesh/RigidGridFlux.hpp"

namespace numels::motion {

struct MeshPlacement {
    body::RigidBodyState state;  ///< of the reference point: p, R, V (inertial), omega (mesh axes)
    Vec3 centre = Vec3::Zero();  ///< c, the reference point in mesh coordinates
    bool moving = false;         ///< false for a mesh at rest (every map the identity)

    Vec3 toInertialPoint(const Vec3& x) const { return state.toInertial(x - centre); }
    Vec3 toMeshVector(const Vec3& inertial) const { return state.orientation.conjugate() * inertial; }
    Vec3 toInertialVector(const Vec3& v) const { return state.orientation * v; }
    /// The grid's velocity at mesh point x, in mesh components.
    Vec3 gridVelocity(const Vec3& x) const {
        return toMeshVector(state.velocity) + state.angularVelocity.cross(x - centre);
    }
    /// The same as a rigid velocity field for mesh::rigidGridFlux.
    mesh::RigidVelocity rigidVelocity() const { return {toMeshVector(state.velocity), state.angularVelocity, centre}; }
};

}  // namespace numels::motion
