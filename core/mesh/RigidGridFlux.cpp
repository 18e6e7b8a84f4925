#include "mesh/RigidGridFlux.hpp"

#include "mesh/MeshGeometry.hpp"

#include <stdexcept>

namespace numels::mesh {

void rigidGridFlux(const MeshGeometry& geometry, const RigidVelocity& motion, std::span<double> flux) {
    const std::size_t nFaces = geometry.Sf.size();
    if (flux.size() < nFaces || geometry.areaMoment.size() != nFaces)
        throw std::invalid_argument("rigidGridFlux: flux or the area moments do not match the faces");
    const Vec3& V = motion.velocity;
    const Vec3& omega = motion.angularVelocity;
    // omega . (M - x_G x S) = omega . M - (omega x x_G) . S: one dot product per face for the rotation.
    const Vec3 translation = V - omega.cross(motion.centre);
    for (std::size_t f = 0; f < nFaces; ++f)
        flux[f] = translation.dot(geometry.Sf[f]) + omega.dot(geometry.areaMoment[f]);
}

}  // namespace numels::mesh
