#include "MeshTestSupport.hpp"

#include "fields/CellTetrahedra.hpp"
#include "fields/PlaneClipping.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace numels {
namespace {

using fields::Plane;
using fields::Tetrahedron;

// The volume of the unit cube below a.x <= d, by inclusion-exclusion of the
// corner simplices (every a_k non-zero; a negative one mirrors its axis).
double unitCubeBelow(Vec3 a, double d) {
    for (int k = 0; k < 3; ++k)
        if (a[k] < 0) {  // a_k x_k = a_k + |a_k| (1 - x_k)
            d -= a[k];
            a[k] = -a[k];
        }
    double sum = 0;
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 v(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
        const double r = std::max(0.0, d - a.dot(v));
        sum += ((corner & 1) ^ ((corner >> 1) & 1) ^ ((corner >> 2) & 1) ? -1.0 : 1.0) * r * r * r;
    }
    return sum / (6 * a.x() * a.y() * a.z());
}

std::vector<Tetrahedron> tetsOf(const mesh::PolyMesh& m, Index cell) {
    std::vector<Tetrahedron> tets;
    fields::cellTetrahedra(m, cell, tets);
    return tets;
}

double fraction(const std::vector<Tetrahedron>& tets, const Plane& p) { return fields::fractionInside(tets, {&p, 1}); }

TEST(PlaneClipping, CornerOfATetrahedronHasTheCubeOfItsSize) {
    const Tetrahedron t{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
    const Plane p{Vec3(1, 1, 1), 0.4};
    EXPECT_NEAR(fields::volumeInside(t, {&p, 1}), 0.4 * 0.4 * 0.4 / 6, 1e-15);
    const Tetrahedron inverted{t.a, t.c, t.b, t.d};
    EXPECT_NEAR(fields::volumeInside(inverted, {&p, 1}), -0.4 * 0.4 * 0.4 / 6, 1e-15);
    const Plane beyond{Vec3(-1, -1, -1), -0.4};  // the rest of the tetrahedron
    EXPECT_NEAR(fields::volumeInside(t, {&beyond, 1}), (1 - 0.4 * 0.4 * 0.4) / 6, 1e-15);
}

TEST(PlaneClipping, TetrahedraOfACellSumToItsVolume) {
    const auto cube = test::boxMesh(Vec3(1, 1, 1), 3, 3, 3);
    const auto warped = test::warpedMesh(*cube, Vec3(1, 1, 1), Vec3::Constant(1.0 / 3), 0.3, 7);
    for (Index c = 0; c < warped->nCells(); ++c) {
        double sum = 0;
        for (const auto& t : tetsOf(*warped, c)) sum += t.signedVolume();
        EXPECT_NEAR(sum, warped->geometry().V[c], 1e-15);
    }
}

TEST(PlaneClipping, PlanesCutAUnitCubeHexExactly) {
    const auto cube = test::boxMesh(Vec3(1, 1, 1), 1, 1, 1);
    const auto tets = tetsOf(*cube, 0);
    EXPECT_NEAR(fraction(tets, {Vec3(0, 0, 1), 0.3}), 0.3, 1e-15);
    EXPECT_NEAR(fraction(tets, {Vec3(1, 1, 0) / std::sqrt(2.0), 0.5 / std::sqrt(2.0)}), 0.125, 1e-15);
    EXPECT_NEAR(fraction(tets, {Vec3(1, 1, 1), 0.5}), 0.5 * 0.5 * 0.5 / 6, 1e-15);
    EXPECT_NEAR(fraction(tets, {Vec3(1, 1, 1), 1.5}), 0.5, 1e-15);
    EXPECT_NEAR(fraction(tets, {Vec3(1, 1, 1), 2.5}), 1 - 0.5 * 0.5 * 0.5 / 6, 1e-15);
    // Oblique planes at positions and angles that cut three to six edges
    // (fractions 0.19, 0.64, 0.48, 0.50; measured errors below 1.2e-15).
    for (const auto& [a, d] : {std::pair{Vec3(1, 2, 3), 2.0}, std::pair{Vec3(0.3, -1.1, 0.7), 0.1},
                               std::pair{Vec3(-0.2, 0.5, -2.0), -0.9}, std::pair{Vec3(1, 1, 0.01), 1.0}}) {
        SCOPED_TRACE(testing::Message() << "plane " << a.transpose() << " . x <= " << d);
        EXPECT_NEAR(fraction(tets, {a, d}), unitCubeBelow(a, d), 1e-12);
    }
    EXPECT_EQ(fraction(tets, {Vec3(0, 0, 1), -0.1}), 0.0);
    EXPECT_EQ(fraction(tets, {Vec3(0, 0, 1), 1.1}), 1.0);
}

TEST(PlaneClipping, PlanesCutASkewedHexLikeTheCubeItIsMappedFrom) {
    // x' = M x + t maps the unit cube onto a parallelepiped and n . x' <= d onto
    // (M^T n) . x <= d - n . t: the same fraction of the cube (here 0.54, 0.15
    // and 0.62; measured errors below 4e-16).
    Mat3 M;
    M << 1.2, 0.5, 0.1, -0.2, 0.9, 0.4, 0.3, -0.1, 1.1;
    const Vec3 t(0.2, -0.4, 1.0);
    const auto cube = test::boxMesh(Vec3(1, 1, 1), 1, 1, 1);
    const auto skewed = test::movedMesh(*cube, [&](const Vec3& x) { return Vec3(M * x + t); });
    const auto tets = tetsOf(*skewed, 0);
    for (const auto& [n, d] : {std::pair{Vec3(0.2, 1.0, 0.3), 0.9}, std::pair{Vec3(1.0, -0.7, 0.5), 1.3},
                               std::pair{Vec3(-0.4, 0.3, 1.0), 1.4}}) {
        SCOPED_TRACE(testing::Message() << "plane " << n.transpose() << " . x <= " << d);
        EXPECT_NEAR(fraction(tets, {n, d}), unitCubeBelow(M.transpose() * n, d - n.dot(t)), 1e-12);
    }
}

TEST(PlaneClipping, HorizontalPlanesCutAFrustumByItsCrossSections) {
    // A square frustum: side 1 at z = 0 to 1/2 at z = 1 (planar faces, not a
    // parallelepiped). Below z = h: integral of (1 - h/2)^2 = (2/3)(1 - (1 - h/2)^3).
    const auto cube = test::boxMesh(Vec3(1, 1, 1), 1, 1, 1);
    const auto frustum = test::movedMesh(*cube, [](const Vec3& x) {
        const double scale = 1 - 0.5 * x.z();
        return Vec3(0.5 + (x.x() - 0.5) * scale, 0.5 + (x.y() - 0.5) * scale, x.z());
    });
    const auto tets = tetsOf(*frustum, 0);
    auto below = [](double h) { return (2.0 / 3) * (1 - std::pow(1 - 0.5 * h, 3)); };
    for (double h : {0.1, 0.4, 0.77}) EXPECT_NEAR(fraction(tets, {Vec3(0, 0, 1), h}), below(h) / below(1), 1e-12);
}

TEST(PlaneClipping, SixPlanesCutACellToTheBoxInsideIt) {
    const auto cube = test::boxMesh(Vec3(1, 1, 1), 1, 1, 1);
    const std::vector<Plane> box{{Vec3(1, 0, 0), 0.7},  {Vec3(-1, 0, 0), -0.2}, {Vec3(0, 1, 0), 0.9},
                                 {Vec3(0, -1, 0), -0.5}, {Vec3(0, 0, 1), 1.3},  {Vec3(0, 0, -1), 0.1}};
    EXPECT_NEAR(fields::fractionInside(tetsOf(*cube, 0), box), 0.5 * 0.4 * 1.0, 1e-15);
}

}  // namespace
}  // namespace numels
