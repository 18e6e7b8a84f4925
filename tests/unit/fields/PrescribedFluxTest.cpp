#include "FieldTestSupport.hpp"

#include "fields/VelocityField.hpp"
#include "fvm/PrescribedFlux.hpp"
#include "mesh/PolyMesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace numels {
namespace {

std::unique_ptr<fields::VelocityField> velocity(const std::string& json) {
    return registry::Registry<fields::VelocityField>::instance().create({}, Dict::parse(json, "case.json"));
}

double maxCellDivergence(const mesh::PolyMesh& mesh, const std::vector<double>& flux) {
    std::vector<double> div(mesh.nCells(), 0.0);
    for (Index f = 0; f < mesh.nFaces(); ++f) {
        div[mesh.owner()[f]] += flux[f];
        if (f < mesh.nInternalFaces()) div[mesh.neighbour()[f]] -= flux[f];
    }
    double m = 0;
    for (double d : div) m = std::max(m, std::abs(d));
    return m;
}

TEST(PrescribedFlux, StreamFunctionFluxesAreDivergenceFreeToRoundOff) {
    const auto mesh = test::unitSquare(16);
    std::vector<double> flux(mesh->nFaces());
    fvm::prescribedFlux(*mesh, *velocity(R"({"type": "singleVortex", "period": 2})"), 0.3, flux);
    EXPECT_LT(maxCellDivergence(*mesh, flux), 1e-16);
    // and no flux leaves the unit square
    for (Index f = mesh->nInternalFaces(); f < mesh->nFaces(); ++f) EXPECT_NEAR(flux[f], 0.0, 1e-17);
}

TEST(PrescribedFlux, FaceFluxIsTheIntegralOfTheNormalVelocity) {
    const auto mesh = test::unitSquare(8);
    std::vector<double> flux(mesh->nFaces());
    fvm::prescribedFlux(*mesh, *velocity(R"({"type": "uniform", "speed": 2, "angle": 30})"), 0.0, flux);
    const auto& g = mesh->geometry();
    const Vec3 U(2 * std::cos(M_PI / 6), 2 * std::sin(M_PI / 6), 0);
    for (Index f = 0; f < mesh->nFaces(); ++f) EXPECT_NEAR(flux[f], U.dot(g.Sf[f]), 1e-15);
}

TEST(PrescribedFlux, SolidBodyRotationTurnsCounterClockwise) {
    const auto v = velocity(R"({"type": "solidBodyRotation", "centre": [0.5, 0.5, 0], "period": 6.283185307179586})");
    EXPECT_TRUE(v->value(Vec3(1.0, 0.5, 0), 0).isApprox(Vec3(0, 0.5, 0)));
    EXPECT_NEAR(v->value(Vec3(0.5, 1.0, 0), 0).x(), -0.5, 1e-15);
}

}  // namespace
}  // namespace numels

#include "mesh/PointDisplacement.hpp"

namespace numels {
namespace {

TEST(PointDisplacement, MovesInteriorPointsAndKeepsBoundaryAndVolume) {
    const auto mesh = test::unitSquare(16);
    const auto moved = mesh::displacePoints(*mesh, Dict::parse(R"({"type": "sinusoidal", "amplitude": 0.08})", "case.json"));
    ASSERT_EQ(moved->nCells(), mesh->nCells());
    double volume = 0, maxShift = 0;
    for (Index c = 0; c < moved->nCells(); ++c) {
        EXPECT_GT(moved->geometry().V[c], 0.0);
        volume += moved->geometry().V[c];
    }
    for (Index p = 0; p < mesh->nPoints(); ++p) maxShift = std::max(maxShift, (moved->points()[p] - mesh->points()[p]).norm());
    EXPECT_NEAR(volume, 0.1, 1e-12);  // the box is unchanged: only interior points moved
    EXPECT_GT(maxShift, 0.05);
    // Points on the walls (x = 0) stay where they were.
    for (Index p = 0; p < mesh->nPoints(); ++p)
        if (mesh->points()[p].x() == 0.0) {
            EXPECT_TRUE(moved->points()[p].isApprox(mesh->points()[p]));
        }
}

}  // namespace
}  // namespace numels
