#pragma once
// The grid flux of a rigidly moving mesh (DESIGN.md §2): a rigid motion with
// translational velocity V, angular velocity omega and centre of rotation x_G
// moves the point x at u_g = V + omega x (x - x_G), so the volume a face f
// sweeps per unit time is
//     F_f = integral_f u_g . n dA = V . S_f + omega . (M_f - x_G x S_f),
// with M_f = integral_f x x n dA the face's area moment (MeshGeometry::
// areaMoment). Summed over a closed cell (outward orientation) S_f and M_f
// each sum to zero exactly, so the space conservation law holds to round-off
// even on warped faces; the centroid form (V + omega x (C_f - x_G)) . S_f does
// not (its error is of the order of the faces' warp).
//
// The flux is a scalar: give V, omega and x_G in the frame of the geometry
// (the body frame, where it is computed once), and the flux is that of the
// inertial motion. On a cyclic face the flux is the owner side's; a rotating
// mesh with cyclic faces has no periodic grid velocity (the neighbour side
// differs by (omega x shift) . S_f), so such a case must be refused upstream.
//
//   rigidGridFlux(mesh.geometry(), {V, omega, xG}, gridFlux);   // one value per face
#include "Export.hpp"
#include "Types.hpp"

#include <span>

namespace numels::mesh {

struct MeshGeometry;

/// A rigid velocity field u(x) = velocity + angularVelocity x (x - centre).
struct RigidVelocity {
    Vec3 velocity = Vec3::Zero();         ///< V [m/s], of the point `centre`
    Vec3 angularVelocity = Vec3::Zero();  ///< omega [rad/s]
    Vec3 centre = Vec3::Zero();           ///< x_G [m], the centre of rotation
};

/// flux[f] = V . S_f + omega . (M_f - x_G x S_f) for every face (flux has nFaces entries).
NUMELS_API void rigidGridFlux(const MeshGeometry& geometry, const RigidVelocity& motion, std::span<double> flux);

}  // namespace numels::mesh
