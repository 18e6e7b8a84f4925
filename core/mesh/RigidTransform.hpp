#pragma once
// A rigid placement of a mesh, x -> R x + t (R a rotation matrix): what the
// placement of a rigidly moving grid relies on. The geometry of the placed
// mesh is that of the original, rotated: S_f -> R S_f, C_f -> R C_f + t,
// C -> R C + t, d -> R d, V, |S_f| and w unchanged, and the area moment
// M_f -> R M_f + t x (R S_f). Cyclic shifts and translations rotate with it.
//
//   const Mat3 R = Eigen::AngleAxisd(0.1, Vec3::UnitZ()).toRotationMatrix();
//   const auto placed = rigidlyTransformed(mesh, R, Vec3(1, 0, 0));
#include "Export.hpp"
#include "Types.hpp"

#include <memory>
#include <span>
#include <vector>

namespace numels::mesh {

class PolyMesh;

/// Each point mapped to R x + t.
NUMELS_API std::vector<Vec3> transformedPoints(std::span<const Vec3> points, const Mat3& R, const Vec3& t);

/// A copy of `mesh` (same topology and patches) with every point mapped to R x + t.
NUMELS_API std::unique_ptr<PolyMesh> rigidlyTransformed(const PolyMesh& mesh, const Mat3& R, const Vec3& t);

}  // namespace numels::mesh
