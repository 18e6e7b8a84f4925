// Face and cell geometry (MeshGeometry) against values worked out by hand.
#include "DartMesh.hpp"
#include "MeshTestSupport.hpp"

#include "mesh/MeshGeometry.hpp"

namespace numels::mesh::test {
namespace {

constexpr double tol = 1e-12;

void expectNear(const Vec3& a, const Vec3& b, double t = tol) {
    EXPECT_NEAR(a.x(), b.x(), t);
    EXPECT_NEAR(a.y(), b.y(), t);
    EXPECT_NEAR(a.z(), b.z(), t);
}

// Corners of a hexahedron in block order (0-3 below, counter-clockwise seen
// from above, 4-7 above them), and its six faces, outward.
std::initializer_list<std::initializer_list<Index>> hexFaces = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4},
                                                                {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};

TEST(MeshGeometry, SkewedHexahedronVolumeAndCentreMatchHandValues) {
    // A parallelepiped on edges a = (2,0,0), b = (0.5,1,0), c = (0.3,0.4,1.5):
    // V = a . (b x c) = (2,0,0) . (1.5, -0.75, -0.1) = 3, centre (a + b + c)/2 = (1.4, 0.7, 0.75).
    const Vec3 a(2, 0, 0), b(0.5, 1, 0), c(0.3, 0.4, 1.5), o = Vec3::Zero();
    const PolyMesh mesh = oneCell({o, a, a + b, b, c, a + c, a + b + c, b + c}, hexFaces);
    const auto& g = mesh.geometry();
    EXPECT_NEAR(g.V[0], 3.0, tol);
    expectNear(g.C[0], Vec3(1.4, 0.7, 0.75));
    // Face x+ (a, a+b, a+b+c, a+c): Sf = b x c, centre a + (b + c)/2.
    expectNear(g.Sf[1], Vec3(1.5, -0.75, -0.1));
    expectNear(g.Cf[1], Vec3(2.4, 0.7, 0.75));
    // Face z- (0, b, a+b, a): Sf = -(a x b) = (0, 0, -2), centre (a + b)/2.
    expectNear(g.Sf[4], Vec3(0, 0, -2));
    expectNear(g.Cf[4], Vec3(1.25, 0.5, 0));
    EXPECT_NEAR(g.magSf[4], 2.0, tol);
}

TEST(MeshGeometry, FrustumVolumeAndCentroidMatchHandValues) {
    // A square frustum: base 2 x 2 at z = 0, top 1 x 1 at z = h = 3, both centred on the z axis.
    // V = h/3 (A1 + A2 + sqrt(A1 A2)) = 1 (4 + 1 + 2) = 7;
    // z_c = h (A1 + 2 sqrt(A1 A2) + 3 A2) / (4 (A1 + sqrt(A1 A2) + A2)) = 3 (4 + 4 + 3) / 28 = 33/28.
    const PolyMesh mesh = oneCell({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0},
                                   {-0.5, -0.5, 3}, {0.5, -0.5, 3}, {0.5, 0.5, 3}, {-0.5, 0.5, 3}},
                                  hexFaces);
    EXPECT_NEAR(mesh.geometry().V[0], 7.0, tol);
    expectNear(mesh.geometry().C[0], Vec3(0, 0, 33.0 / 28.0));
}

TEST(MeshGeometry, ObliquePrismVolumeCentreAndFacesMatchHandValues) {
    // Triangle (0,0,0), (2,0,0), (0,1,0) (area 1) translated by t = (0.5, 0.5, 2):
    // V = area x height = 2; centre = triangle centroid (2/3, 1/3, 0) + t/2 = (11/12, 7/12, 1).
    const Vec3 t(0.5, 0.5, 2);
    const Vec3 p0(0, 0, 0), p1(2, 0, 0), p2(0, 1, 0);
    const PolyMesh mesh = oneCell({p0, p1, p2, p0 + t, p1 + t, p2 + t},
                                  {{0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}});
    const auto& g = mesh.geometry();
    EXPECT_NEAR(g.V[0], 2.0, tol);
    expectNear(g.C[0], Vec3(11.0 / 12.0, 7.0 / 12.0, 1.0));
    // Bottom: Sf = (0, 0, -1) at the centroid (2/3, 1/3, 0).
    expectNear(g.Sf[0], Vec3(0, 0, -1));
    expectNear(g.Cf[0], Vec3(2.0 / 3.0, 1.0 / 3.0, 0));
    // Side on p0 p1: a parallelogram on (2,0,0) and t: Sf = (2,0,0) x t = (0, -4, 1), centre p0 + (p1 + t)/2.
    expectNear(g.Sf[2], Vec3(0, -4, 1));
    expectNear(g.Cf[2], Vec3(1.25, 0.25, 1));
    // Side on p1 p2: Sf = (p2 - p1) x t = (-2,1,0) x (0.5,0.5,2) = (2, 4, -1.5).
    expectNear(g.Sf[3], Vec3(2, 4, -1.5));
}

TEST(MeshGeometry, TrapezoidAreaAndCentroidMatchHandValues) {
    // Parallel sides a = 4 (y = 0) and b = 2 (y = h = 2): area (a + b) h / 2 = 6, centroid
    // x = 2 (symmetry), y = h (a + 2b) / (3 (a + b)) = 2 * 8 / 18 = 8/9; not the vertex mean (2, 1).
    const std::vector<Vec3> p{{0, 0, 0}, {4, 0, 0}, {3, 2, 0}, {1, 2, 0}};
    const std::vector<Index> face{0, 1, 2, 3};
    Vec3 Sf, Cf;
    faceAreaAndCentre(p, face, Sf, Cf);
    expectNear(Sf, Vec3(0, 0, 6));
    expectNear(Cf, Vec3(2, 8.0 / 9.0, 0));
}

TEST(MeshGeometry, TriangleAreaVectorFollowsItsPointOrder) {
    // Sf = (b - a) x (c - a) / 2 = (3,0,0) x (0,3,3) / 2 = (0, -4.5, 4.5), centre (1, 1, 1).
    const std::vector<Vec3> p{{0, 0, 0}, {3, 0, 0}, {0, 3, 3}};
    Vec3 Sf, Cf;
    faceAreaAndCentre(p, std::vector<Index>{0, 1, 2}, Sf, Cf);
    expectNear(Sf, Vec3(0, -4.5, 4.5));
    expectNear(Cf, Vec3(1, 1, 1));
    faceAreaAndCentre(p, std::vector<Index>{0, 2, 1}, Sf, Cf);
    expectNear(Sf, Vec3(0, 4.5, -4.5));
}

TEST(MeshGeometry, InterpolationWeightAndDeltaOfTwoUnequalCells) {
    // Cells [0,1] and [1,3] in x (unit square section), sharing the face x = 1.
    // w = d_N / (d_P + d_N) = 1 / (0.5 + 1) = 2/3; d = C_N - C_P = (1.5, 0, 0).
    std::vector<Vec3> p;
    for (double x : {0.0, 1.0, 3.0})
        for (const auto& [y, z] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}) p.emplace_back(x, y, z);
    // Point (x, y, z) = 4 ix + corner, corners (0,0), (1,0), (1,1), (0,1) in (y, z).
    CompactList faces;
    faces.append({4, 5, 6, 7});  // x = 1, normal +x
    faces.append({0, 3, 2, 1});  // x = 0
    faces.append({0, 1, 5, 4});  // cell 0, z = 0
    faces.append({1, 2, 6, 5});  // cell 0, y = 1
    faces.append({2, 3, 7, 6});  // cell 0, z = 1
    faces.append({3, 0, 4, 7});  // cell 0, y = 0
    faces.append({8, 9, 10, 11});  // x = 3
    faces.append({4, 5, 9, 8});  // cell 1, z = 0
    faces.append({5, 6, 10, 9});  // cell 1, y = 1
    faces.append({6, 7, 11, 10});  // cell 1, z = 1
    faces.append({7, 4, 8, 11});  // cell 1, y = 0
    const PolyMesh mesh(p, faces, {0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1}, {1}, {{"walls", PatchType::wall, 1, 10}});
    const auto& g = mesh.geometry();
    EXPECT_NEAR(g.V[0] + g.V[1], 3.0, tol);
    EXPECT_GT(g.Sf[0].x(), 0.0);
    EXPECT_NEAR(g.w[0], 2.0 / 3.0, tol);
    expectNear(g.d[0], Vec3(1.5, 0, 0));
    EXPECT_DOUBLE_EQ(g.w[1], 1.0);
}

TEST(MeshGeometry, InterpolationWeightStaysInZeroOneWhenACentreIsBeyondTheFace) {
    // The dart's centre lies beyond its faces C-D and D-A (DartMesh.hpp): the
    // signed distances d_P < 0 < d_N give d_N / (d_P + d_N) = 1.46 > 1; the
    // absolute ones (OpenFOAM's makeWeights) 0.76.
    const PolyMesh mesh = dartPair();
    const auto& g = mesh.geometry();
    for (Index f : {0, 1}) {
        SCOPED_TRACE(f);
        const double dOwn = g.Sf[f].dot(g.Cf[f] - g.C[0]);
        const double dNei = g.Sf[f].dot(g.C[1] - g.Cf[f]);
        ASSERT_LT(dOwn, 0.0);  // the owner's centre is beyond the face
        ASSERT_GT(dNei, 0.0);
        RecordProperty("signedWeight", std::to_string(dNei / (dOwn + dNei)));
        RecordProperty("weight", std::to_string(g.w[f]));
        EXPECT_GT(dNei / (dOwn + dNei), 1.4);
        EXPECT_NEAR(g.w[f], dNei / (dNei - dOwn), tol);
        EXPECT_GT(g.w[f], 0.7);
        EXPECT_LT(g.w[f], 0.8);
    }
}

TEST(MeshGeometry, InterpolationWeightOfAWarpedPairIsTheAbsoluteDistanceRatio) {
    // Every weight of a skewed and warped pair satisfies w = |d_N| / (|d_P| + |d_N|).
    for (double xD : {1.2, 1.5, 2.0, 2.6}) {
        SCOPED_TRACE(xD);
        const PolyMesh mesh = dartPair(xD);
        const auto& g = mesh.geometry();
        for (Index f = 0; f < mesh.nInternalFaces(); ++f) {
            const double dOwn = std::abs(g.Sf[f].dot(g.Cf[f] - g.C[0]));
            const double dNei = std::abs(g.Sf[f].dot(g.C[1] - g.Cf[f]));
            EXPECT_GE(g.w[f], 0.0);
            EXPECT_LE(g.w[f], 1.0);
            EXPECT_NEAR(g.w[f], dNei / (dOwn + dNei), tol);
        }
    }
}

}  // namespace
}  // namespace numels::mesh::test
