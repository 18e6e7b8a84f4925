// cases/taylorGreen, quick versions (what is measured and why: TaylorGreenRuns.hpp).
#include "TaylorGreenRuns.hpp"

namespace numels::verification {
namespace {

TEST(TaylorGreen, SpatialOrderAtLeast1point8WithCrankNicolson) {
    const std::vector<int> grids{32, 64, 128};
    const std::vector<double> orders = spatialOrders(grids, 0.1, 0.1);
    for (std::size_t i = 1; i <= orders.size(); ++i) recordSpatialOrder(grids, i, orders[i - 1], ">=", 1.8);
    for (double order : orders) EXPECT_GE(order, 1.8);
}

// The whole momentum equation and the projection on non-orthogonal meshes:
// with the over-relaxed correction the order stays at 2.
void nonOrthogonalOrders(const std::vector<std::string>& mesh, const std::string& name) {
    const std::vector<int> grids{32, 64, 128};
    const std::vector<double> orders = spatialOrders(grids, 0.1, 0.1, mesh, name);
    for (std::size_t i = 1; i <= orders.size(); ++i) recordSpatialOrder(grids, i, orders[i - 1], ">=", 1.8);
    for (double order : orders) EXPECT_GE(order, 1.8);
}

TEST(TaylorGreen, SpatialOrderOnASkewedMesh) { nonOrthogonalOrders(skewedPeriodicMesh(), "45-degree skewed mesh"); }

// Without the correction the skewed mesh's error does not fall at all.
TEST(TaylorGreen, NoCorrectionDoesNotConvergeOnTheSkewedMesh) {
    auto mesh = skewedPeriodicMesh();
    mesh.push_back("schemes.nonOrthogonalCorrection=none");
    const std::vector<int> grids{32, 64};
    const double order = spatialOrders(grids, 0.1, 0.1, mesh, "45-degree skewed mesh, no correction")[0];
    recordSpatialOrder(grids, 1, order, "<", 0.5);
    EXPECT_LT(order, 0.5);
}

TEST(TaylorGreen, SpatialOrderOnADistortedMesh) { nonOrthogonalOrders(distortedPeriodicMesh(), "distorted mesh"); }

TEST(TaylorGreen, CrankNicolsonIsSecondOrderInTime) {
    const double order = temporalOrder("CrankNicolson", 64);
    recordMeasure("observed order in time, 64^2", order, ">=", 1.8, "second order (self-convergence)");
    EXPECT_GE(order, 1.8);
}

// Re = 100 on 32^2, where the projection's dt h^2 term dominated the
// fixed-grid differences (order 0.96) until the old flux was carried.
TemporalSeries slowVortex(bool ddtCorrection) {
    return {0.01, 0.5, {0.02, 0.01, 0.005}, {std::string("schemes.ddtCorrection=") + (ddtCorrection ? "true" : "false")},
            ddtCorrection ? "Re 100" : "Re 100, no ddtCorrection"};
}

TEST(TaylorGreen, CrankNicolsonIsSecondOrderInTimeAtRe100) {
    const double order = temporalOrder("CrankNicolson", 32, slowVortex(true));
    recordMeasure("observed order in time, Re 100, 32^2", order, ">=", 1.8, "second order (self-convergence)");
    EXPECT_GE(order, 1.8);
}

TEST(TaylorGreen, WithoutTheDdtCorrectionTheOrderAtRe100IsAboutOne) {
    const double order = temporalOrder("CrankNicolson", 32, slowVortex(false));
    recordMeasure("observed order in time, Re 100, 32^2, no ddtCorrection", order, "<", 1.3,
                  "the dt h^2 term of the projection's flux dominates");
    EXPECT_LT(order, 1.3);
}

TEST(TaylorGreen, EulerIsFirstOrderInTime) {
    const double order = temporalOrder("Euler", 64);
    recordMeasure("observed order in time, 64^2", order, ">", 0.85, "first order (self-convergence), from below");
    EXPECT_GT(order, 0.85);
    recordMeasure("observed order in time, 64^2", order, "<", 1.2, "first order (self-convergence), from above");
    EXPECT_LT(order, 1.2);
}

}  // namespace
}  // namespace numels::verification
