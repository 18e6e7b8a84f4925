// cases/shearFlow (Rider & Kothe 1998 single vortex, T = 2): the shape error
// E1 = sum |alpha(T) - alpha(0)| dx dy of CICSAM falls with refinement
// 32^2 -> 64^2 -> 128^2 at an observed order of at least 1 over the sequence
// and close to 1 on each grid pair; volume is conserved to round-off; alpha
// stays within [0, 1] to the implicit solve's tolerance.
#include "CaseRunner.hpp"
#include "Record.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace numels::verification {
namespace {

ShapeError runShearFlow(int n, const std::string& scheme) {
    const std::string cells = "[" + std::to_string(n) + "," + std::to_string(n) + ",1]";
    AlphaRun r("shearFlow", {"mesh.blocks.0.cells=" + cells, "schemes.convection.alpha=" + scheme});
    r.run();
    return shapeError(*r.mesh, r.solver->alpha().values(), r.solver->initialAlpha());
}

// The implicit alpha solve stops at a normalised residual of 1e-6 (cases/shearFlow solvers.alpha.tolerance).
constexpr double boundTolerance = 1e-6;
// A compressive algebraic scheme smears the interface over a few cells: E1 is first order in h.
constexpr double expectedOrder = 1.0;
// Each grid pair within 10% of it, as the Taylor-Green tests allow 10% below their order 2.
constexpr double pairOrderTolerance = 0.1 * expectedOrder;

TEST(ShearFlow, CicsamConvergesAtFirstOrderOrBetterAndConserves) {
    const ShapeError e32 = runShearFlow(32, "CICSAM");
    const ShapeError e64 = runShearFlow(64, "CICSAM");
    const ShapeError e128 = runShearFlow(128, "CICSAM");
    std::ostringstream trace;  // (a stream: GCC 12 warns falsely on chained std::string +)
    trace << "E1 = " << e32.E1 << ", " << e64.E1 << ", " << e128.E1;
    SCOPED_TRACE(trace.str());
    recordCurve("alphaTransportE1", "shearFlow, CICSAM", {1.0 / 32, 1.0 / 64, 1.0 / 128}, {e32.E1, e64.E1, e128.E1});
    recordMeasure("E1 on 64^2", e64.E1, "<", e32.E1, "E1 on 32^2");
    EXPECT_LT(e64.E1, e32.E1);
    recordMeasure("E1 on 128^2", e128.E1, "<", e64.E1, "E1 on 64^2");
    EXPECT_LT(e128.E1, e64.E1);
    const double order = std::log(e32.E1 / e128.E1) / std::log(4.0);
    recordMeasure("observed order of E1, 32^2 to 128^2", order, ">=", expectedOrder, "first order");
    EXPECT_GE(order, expectedOrder);
    const double order32to64 = std::log2(e32.E1 / e64.E1), order64to128 = std::log2(e64.E1 / e128.E1);
    recordMeasure("observed order of E1, 32^2 to 64^2", order32to64, ">=", expectedOrder - pairOrderTolerance,
                  "first order, less 10%");
    EXPECT_GE(order32to64, expectedOrder - pairOrderTolerance);
    recordMeasure("observed order of E1, 64^2 to 128^2", order64to128, ">=", expectedOrder - pairOrderTolerance,
                  "first order, less 10%");
    EXPECT_GE(order64to128, expectedOrder - pairOrderTolerance);
    for (const auto& e : {e32, e64, e128}) {
        EXPECT_LT(e.volumeError, 1e-12);  // round-off: the update is in flux form
        EXPECT_GE(e.minAlpha, -boundTolerance);
        EXPECT_LE(e.maxAlpha, 1.0 + boundTolerance);
    }
    recordMeasure("largest relative volume error, 3 grids",
                  std::max({e32.volumeError, e64.volumeError, e128.volumeError}), "<", 1e-12, "round-off (flux-form update)");
    recordMeasure("smallest alpha, 3 grids", std::min({e32.minAlpha, e64.minAlpha, e128.minAlpha}), ">=",
                  -boundTolerance, "alpha >= 0, to the implicit iterations' tolerance");
    recordMeasure("largest alpha - 1, 3 grids", std::max({e32.maxAlpha, e64.maxAlpha, e128.maxAlpha}) - 1.0, "<=",
                  boundTolerance, "alpha <= 1, to the implicit iterations' tolerance");
}

TEST(ShearFlow, UpwindIsBoundedAndConservative) {
    const ShapeError e = runShearFlow(32, "upwind");
    recordMeasure("relative volume error, 32^2", e.volumeError, "<", 1e-12, "round-off");
    recordMeasure("smallest alpha, 32^2", e.minAlpha, ">=", -1e-12, "alpha >= 0 to round-off");
    recordMeasure("largest alpha - 1, 32^2", e.maxAlpha - 1.0, "<=", 1e-12, "alpha <= 1 to round-off");
    EXPECT_LT(e.volumeError, 1e-12);
    EXPECT_GE(e.minAlpha, -1e-12);
    EXPECT_LE(e.maxAlpha, 1.0 + 1e-12);
}

// Probes sample the prescribed velocity the mode writes as U: at a cell
// centre, its value there at the probe's time (singleVortex, T = 2).
TEST(ShearFlow, ProbesSampleThePrescribedVelocity) {
    AlphaRun r("shearFlow", {"mesh.blocks.0.cells=[32,32,1]", "time.endTime=0.05",
                             R"(output.functions=[{"type":"probes","name":"u","fields":["U"],"interpolation":"cell","points":[[0.296875,0.703125,0.005]]}])"});
    r.loop->run();
    const auto table = ReferenceTable::read(r.outputDir / "history" / "u.csv");
    const double t = table.column("t [s]").back(), x = 0.296875, y = 0.703125;
    const double pi = 3.14159265358979323846, cosine = std::cos(pi * t / 2.0);
    const double u = 2.0 * std::pow(std::sin(pi * x), 2) * std::sin(pi * y) * std::cos(pi * y) * cosine;
    const double v = -2.0 * std::pow(std::sin(pi * y), 2) * std::sin(pi * x) * std::cos(pi * x) * cosine;
    ASSERT_GT(std::abs(u), 0.1);
    EXPECT_NEAR(table.column("U_x@0").back(), u, 1e-9);
    EXPECT_NEAR(table.column("U_y@0").back(), v, 1e-9);
}

}  // namespace
}  // namespace numels::verification
