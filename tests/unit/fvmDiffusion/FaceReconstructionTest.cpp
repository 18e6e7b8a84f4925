// FaceReconstruction (core/fvm): the cell vector from face fluxes q_f = a . S_f,
// which the balanced-force pressure correction uses for the cell acceleration.
// A uniform vector must come back exactly on any polyhedral cell (the tensor
// sum_f S_f S_f^T / |S_f| times a equals sum_f S_f q_f / |S_f|), and in 2-D the
// empty direction must stay zero.
#include "DiffusionMeshes.hpp"
#include "fvm/FaceReconstruction.hpp"

#include <gtest/gtest.h>

namespace numels::test {
namespace {

double worstError(const mesh::PolyMesh& mesh, const Vec3& a, const Vec3& expected) {
    std::vector<double> q(mesh.nFaces());
    for (Index f = 0; f < mesh.nFaces(); ++f) q[f] = a.dot(mesh.geometry().Sf[f]);
    std::vector<Vec3> cells(mesh.nCells());
    fvm::FaceReconstruction(mesh).reconstruct(q, cells);
    double worst = 0;
    for (const Vec3& c : cells) worst = std::max(worst, (c - expected).norm());
    return worst;
}

TEST(FaceReconstruction, UniformVectorExactOnSquareSkewedAndDistorted2DMeshes) {
    const Vec3 a(0.3, -9.81, 0.0);
    for (auto kind : {MeshKind::orthogonal, MeshKind::skewed, MeshKind::distorted}) {
        const auto mesh = makeMesh(kind, 8);
        EXPECT_LT(worstError(*mesh, a, a), 1e-13) << toString(kind);
        // A component along the empty direction has no faces to act on: it comes back as zero.
        EXPECT_LT(worstError(*mesh, Vec3(0.3, -9.81, 2.0), a), 1e-13) << toString(kind);
    }
}

TEST(FaceReconstruction, UniformVectorExactOnADistortedCube) {
    const Vec3 a(1.5, -0.25, 4.0);
    EXPECT_LT(worstError(*distortedCube(5), a, a), 1e-12);
}

}  // namespace
}  // namespace numels::test
