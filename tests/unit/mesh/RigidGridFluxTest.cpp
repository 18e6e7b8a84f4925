// Space conservation of a rigidly moving grid (RigidGridFlux, MeshGeometry::
// areaMoment) on warped faces, and the rigid placement of a mesh (RigidTransform).
#include "MeshTestSupport.hpp"

#include "mesh/RigidGridFlux.hpp"
#include "mesh/RigidTransform.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <random>

namespace numels::mesh::test {
namespace {

// A rotation about an axis well off the cells, with a translation.
const RigidVelocity motion{Vec3(0.2, 0.1, -0.4), Vec3(0.3, -0.7, 1.1), Vec3(3.0, -2.0, 5.0)};

std::initializer_list<std::initializer_list<Index>> hexFaces = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4},
                                                                {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};

/// The unit cube with corner 6 moved off the planes of its three faces.
PolyMesh warpedHex() {
    return oneCell({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1.2, 1.3, 1.25}, {0, 1, 1}},
                   hexFaces);
}

/// A 3 x 3 x 3 block with every point (boundary ones too) moved at random by up to 15% of a cell.
std::unique_ptr<PolyMesh> warpedBlock() {
    const auto block = meshFromJson(R"({"type": "block", "blocks": [{"min": [0, 0, 0], "max": [1, 1, 1],
        "cells": [3, 3, 3], "patches": {"x-": "walls", "x+": "walls", "y-": "walls", "y+": "walls",
        "z-": "walls", "z+": "walls"}}], "patches": {"walls": {"type": "wall"}}})");
    std::mt19937 random(11);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    std::vector<Vec3> points = block->points();
    for (Vec3& p : points) p += Vec3(u(random), u(random), u(random));
    return std::make_unique<PolyMesh>(std::move(points), block->faces(), block->owner(), block->neighbour(),
                                      block->patches());
}

/// Per cell, |sum of outward face fluxes| / sum of |face fluxes|.
std::vector<double> relativeImbalance(const PolyMesh& mesh, const std::vector<double>& flux) {
    std::vector<double> sum(mesh.nCells(), 0.0), size(mesh.nCells(), 0.0);
    for (Index f = 0; f < mesh.nFaces(); ++f) {
        sum[mesh.owner()[f]] += flux[f];
        size[mesh.owner()[f]] += std::abs(flux[f]);
        if (f < mesh.nInternalFaces()) {
            sum[mesh.neighbour()[f]] -= flux[f];
            size[mesh.neighbour()[f]] += std::abs(flux[f]);
        }
    }
    for (Index c = 0; c < mesh.nCells(); ++c) sum[c] = std::abs(sum[c]) / size[c];
    return sum;
}

std::vector<double> momentFlux(const PolyMesh& mesh) {
    std::vector<double> flux(mesh.nFaces());
    rigidGridFlux(mesh.geometry(), motion, flux);
    return flux;
}

/// (V + omega x (C_f - x_G)) . S_f: the rigid velocity at the face centre.
std::vector<double> centroidFlux(const PolyMesh& mesh) {
    const auto& g = mesh.geometry();
    std::vector<double> flux(mesh.nFaces());
    for (Index f = 0; f < mesh.nFaces(); ++f)
        flux[f] = (motion.velocity + motion.angularVelocity.cross(g.Cf[f] - motion.centre)).dot(g.Sf[f]);
    return flux;
}

double maxOf(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

std::string scientific(double x) {
    std::ostringstream s;
    s << std::scientific << std::setprecision(2) << x;
    return s.str();
}

TEST(RigidGridFlux, AreaMomentOfAPlanarFaceIsCentreCrossArea) {
    // A planar face: integral of x over it is C_f |S_f|, so M_f = C_f x S_f.
    const PolyMesh mesh = oneCell({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0},
                                   {-0.5, -0.5, 3}, {0.5, -0.5, 3}, {0.5, 0.5, 3}, {-0.5, 0.5, 3}},
                                  hexFaces);
    const auto& g = mesh.geometry();
    for (Index f = 0; f < mesh.nFaces(); ++f)
        EXPECT_LT((g.areaMoment[f] - g.Cf[f].cross(g.Sf[f])).norm(), 1e-14 * (1 + g.Cf[f].norm() * g.magSf[f]));
}

TEST(RigidGridFlux, AreaMomentsOfAClosedWarpedCellSumToZero) {
    const PolyMesh mesh = warpedHex();
    const auto& g = mesh.geometry();
    Vec3 sum = Vec3::Zero(), centroidSum = Vec3::Zero();
    double size = 0;
    for (Index f = 0; f < mesh.nFaces(); ++f) {
        sum += g.areaMoment[f];
        centroidSum += g.Cf[f].cross(g.Sf[f]);
        size += g.areaMoment[f].norm();
    }
    EXPECT_LT(sum.norm(), 1e-15 * size);
    EXPECT_GT(centroidSum.norm(), 1e-4 * size);  // the centroid form is off by the warp
}

TEST(RigidGridFlux, WarpedHexahedronConservesSpaceOnlyWithAreaMoments) {
    const PolyMesh mesh = warpedHex();
    const double withMoments = relativeImbalance(mesh, momentFlux(mesh))[0];
    const double withCentroids = relativeImbalance(mesh, centroidFlux(mesh))[0];
    RecordProperty("imbalanceMoments", scientific(withMoments));
    RecordProperty("imbalanceCentroids", scientific(withCentroids));
    EXPECT_LT(withMoments, 1e-14);
    EXPECT_GT(withCentroids, 1e-4);
}

TEST(RigidGridFlux, WarpedBlockConservesSpaceInEveryCellOnlyWithAreaMoments) {
    const auto mesh = warpedBlock();
    const double withMoments = maxOf(relativeImbalance(*mesh, momentFlux(*mesh)));
    const double withCentroids = maxOf(relativeImbalance(*mesh, centroidFlux(*mesh)));
    RecordProperty("imbalanceMoments", scientific(withMoments));
    RecordProperty("imbalanceCentroids", scientific(withCentroids));
    EXPECT_LT(withMoments, 1e-14);
    EXPECT_GT(withCentroids, 1e-6);
}

TEST(RigidGridFlux, TranslationAloneIsTheVolumeFluxOfTheAreaVector) {
    const auto mesh = warpedBlock();
    const Vec3 V(0.3, -1.2, 0.7);
    std::vector<double> flux(mesh->nFaces());
    rigidGridFlux(mesh->geometry(), {V, Vec3::Zero(), Vec3(4, 5, 6)}, flux);
    for (Index f = 0; f < mesh->nFaces(); ++f) EXPECT_DOUBLE_EQ(flux[f], V.dot(mesh->geometry().Sf[f]));
    std::vector<double> tooShort(mesh->nFaces() - 1);
    EXPECT_THROW(rigidGridFlux(mesh->geometry(), motion, tooShort), std::invalid_argument);
}

TEST(RigidTransform, PlacedGeometryIsTheRotatedOriginal) {
    const auto mesh = warpedBlock();
    const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    const Vec3 t(10.0, -5.0, 2.0);
    const auto placed = rigidlyTransformed(*mesh, R, t);
    const auto& a = mesh->geometry();
    const auto& b = placed->geometry();
    ASSERT_EQ(b.Sf.size(), a.Sf.size());
    constexpr double tol = 1e-13;  // relative to the size of the quantity (positions are about 10)
    for (Index f = 0; f < mesh->nFaces(); ++f) {
        EXPECT_LT((b.Sf[f] - R * a.Sf[f]).norm(), tol * a.magSf[f]);
        EXPECT_NEAR(b.magSf[f], a.magSf[f], tol * a.magSf[f]);
        EXPECT_LT((b.Cf[f] - (R * a.Cf[f] + t)).norm(), tol * b.Cf[f].norm());
        EXPECT_LT((b.d[f] - R * a.d[f]).norm(), tol * (b.Cf[f].norm() + a.d[f].norm()));
        EXPECT_NEAR(b.w[f], a.w[f], 1e-12);
        const Vec3 moment = R * a.areaMoment[f] + t.cross(R * a.Sf[f]);
        EXPECT_LT((b.areaMoment[f] - moment).norm(), tol * b.Cf[f].norm() * a.magSf[f]);
    }
    for (Index c = 0; c < mesh->nCells(); ++c) {
        EXPECT_NEAR(b.V[c], a.V[c], tol * a.V[c]);
        EXPECT_LT((b.C[c] - (R * a.C[c] + t)).norm(), tol * b.C[c].norm());
    }
    // The placed mesh still conserves space under the same (rotated) motion.
    EXPECT_LT(maxOf(relativeImbalance(*placed, momentFlux(*placed))), 1e-14);
}

TEST(RigidTransform, PointsMapToRotationPlusTranslation) {
    const Mat3 R = Eigen::AngleAxisd(0.5 * M_PI, Vec3::UnitZ()).toRotationMatrix();
    const std::vector<Vec3> points{{1, 0, 0}, {0, 2, 3}};
    const auto out = transformedPoints(points, R, Vec3(1, 1, 1));
    EXPECT_LT((out[0] - Vec3(1, 2, 1)).norm(), 1e-15);
    EXPECT_LT((out[1] - Vec3(-1, 1, 4)).norm(), 1e-15);
}

}  // namespace
}  // namespace numels::mesh::test
