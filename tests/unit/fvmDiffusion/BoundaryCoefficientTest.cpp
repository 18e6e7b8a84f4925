// The coefficient 1 / (n . d) of a boundary face's normal gradient
// (PatchField::deltaCoeff, the boundary k_b of NonOrthogonalSplit): floored
// like the internal faces' (n . d >= 0.05 |d|, NormalDistance.hpp) on a wall
// cell whose centre is nearly on, or beyond, the face.
#include "DartMesh.hpp"
#include "DiffusionTestSupport.hpp"

#include "fvm/NonOrthogonalCorrection.hpp"
#include "mesh/NormalDistance.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace numels {
namespace {

/// -gradientCoeffs().internal of a Dirichlet condition on every face: 1 / (n . d) as floored.
std::vector<double> deltaCoeffs(const mesh::PolyMesh& mesh) {
    const auto field = test::makeField(mesh, [](const Vec3&) { return 1.0; });
    std::vector<double> internal(mesh.nFaces()), boundary(mesh.nFaces());
    field->boundary(0).gradientCoeffs(internal, boundary);
    for (double& c : internal) c = -c;
    return internal;
}

double normalDistance(const mesh::PolyMesh& mesh, Index f) {
    const auto& g = mesh.geometry();
    return g.Sf[f].dot(g.d[f]) / g.magSf[f];
}

double floorCoeff(const mesh::PolyMesh& mesh, Index f) {
    return 1.0 / (mesh::minDeltaCosine * mesh.geometry().d[f].norm());
}

TEST(BoundaryCoefficient, CellCentreBeyondTheFaceGetsTheInternalFacesFloor) {
    // The dart's centre lies beyond its faces 0 and 1 (n . d = -0.188): a
    // floor of 1e-300 gave them 1e300.
    const mesh::PolyMesh mesh = mesh::test::dartCell(2.0);
    const auto coeffs = deltaCoeffs(mesh);
    for (Index f : {0, 1}) {
        SCOPED_TRACE(f);
        ASSERT_LT(normalDistance(mesh, f), 0.0);
        EXPECT_NEAR(coeffs[f], floorCoeff(mesh, f), 1e-12 * floorCoeff(mesh, f));
        EXPECT_LT(coeffs[f], 30.0);  // 1 / (0.05 |d|), |d| = 0.77
    }
    for (Index f = 2; f < mesh.nFaces(); ++f) EXPECT_DOUBLE_EQ(coeffs[f], 1.0 / normalDistance(mesh, f));
}

/// One flat, sheared cell: the parallelogram (0,0), (1,0), (1+s,h), (s,h) times [0, 1] in z.
mesh::PolyMesh shearedCell(double s, double h) {
    std::vector<Vec3> p;
    for (double z : {0.0, 1.0})
        for (const Vec3& q : {Vec3(0, 0, z), Vec3(1, 0, z), Vec3(1 + s, h, z), Vec3(s, h, z)}) p.push_back(q);
    mesh::CompactList faces;
    for (std::initializer_list<Index> f : {std::initializer_list<Index>{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4},
                                           {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}})
        faces.append(f);
    return mesh::PolyMesh(std::move(p), std::move(faces), std::vector<Index>(6, 0), {},
                          {{"walls", mesh::PatchType::wall, 0, 6}});
}

TEST(BoundaryCoefficient, NearlyTangentialDeltaIsFlooredAtFivePercentOfItsLength) {
    // Shear s = 10, height h = 1e-4: on the faces y = 0 and y = h, n . d = h/2
    // and |d| = 5: 1 / (n . d) would be 2e4; floored, 1 / (0.05 |d|) = 4.
    const mesh::PolyMesh mesh = shearedCell(10.0, 1e-4);
    const auto coeffs = deltaCoeffs(mesh);
    const auto& g = mesh.geometry();
    const fvm::NonOrthogonalSplit split(mesh, fvm::NonOrthogonalCorrection::overRelaxed);
    for (Index f : {2, 3}) {
        SCOPED_TRACE(f);
        EXPECT_NEAR(normalDistance(mesh, f), 0.5e-4, 1e-12);
        EXPECT_NEAR(coeffs[f], floorCoeff(mesh, f), 1e-12 * floorCoeff(mesh, f));
        EXPECT_NEAR(coeffs[f], 4.0, 1e-3);
        // The split's k_b uses the same coefficient: S_f = |S_f| coeff d + k_b.
        const Vec3 k = split.correctionVectors()[f];
        EXPECT_LT((g.magSf[f] * coeffs[f] * g.d[f] + k - g.Sf[f]).norm(), 1e-12 * g.magSf[f] * coeffs[f]);
        EXPECT_LT(k.norm(), (1.0 + 1.0 / mesh::minDeltaCosine) * g.magSf[f]);
    }
}

TEST(BoundaryCoefficient, OrdinaryWallCellsKeepOneOverNormalDistance) {
    const auto mesh = test::distortedSquare(8);
    const auto coeffs = deltaCoeffs(*mesh);
    const auto& left = mesh->patches()[0];
    for (Index i = 0; i < left.size; ++i) EXPECT_DOUBLE_EQ(coeffs[i], 1.0 / normalDistance(*mesh, left.start + i));
}

}  // namespace
}  // namespace numels
