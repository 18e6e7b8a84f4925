#include "mesh/RigidTransform.hpp"

#include "mesh/PolyMesh.hpp"

namespace numels::mesh {

std::vector<Vec3> transformedPoints(std::span<const Vec3> points, const Mat3& R, const Vec3& t) {
    std::vector<Vec3> out;
    out.reserve(points.size());
    for (const Vec3& p : points) out.push_back(R * p + t);
    return out;
}

std::unique_ptr<PolyMesh> rigidlyTransformed(const PolyMesh& mesh, const Mat3& R, const Vec3& t) {
    CyclicFaces cyclic = mesh.cyclic();
    // Shifts are differences of positions: they rotate and do not translate.
    for (Vec3& s : cyclic.shift) s = R * s;
    for (auto& pair : cyclic.pairs) pair.translation = R * pair.translation;
    return std::make_unique<PolyMesh>(transformedPoints(mesh.points(), R, t), mesh.faces(), mesh.owner(),
                                      mesh.neighbour(), mesh.patches(), std::move(cyclic));
}

}  // namespace numels::mesh
