// cases/cavity against Ghia, Ghia & Shin (1982), Re = 100 on 64^2: the RMS
// difference of u along x = 0.5 and of v along y = 0.5 at Ghia's 17 points,
// in lid-speed units, below 0.01 (a second-order code at this resolution
// typically agrees to about 0.01: tests/verification/data/README.md); the
// primary vortex within 0.5% of Ghia's psi_min and one Ghia grid spacing of
// its centre; and every step's flux divergence-free to the pressure solver's
// tolerance.
#include "GhiaComparison.hpp"
#include "Record.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace numels::verification {
namespace {

// cases/distortedCavity: the same flow on a mesh with up to 45 degrees of
// non-orthogonality (average 23); the over-relaxed correction keeps the
// difference from Ghia within 1.5 times the orthogonal mesh's.
TEST(DistortedCavity, GhiaErrorWithinOneAndAHalfTimesTheOrthogonalMesh) {
    FlowRun orthogonal("cavity", {"mesh.blocks.0.cells=[64,64,1]", "output.functions=[]"});
    orthogonal.run();
    FlowRun distorted("distortedCavity", {"mesh.blocks.0.cells=[64,64,1]", "output.functions=[]"});
    distorted.run();
    ASSERT_TRUE(distorted.solver->steady());
    const GhiaErrors e0 = ghiaErrors(orthogonal, 100), e1 = ghiaErrors(distorted, 100);
    RecordProperty("orthogonal", std::to_string(e0.u) + " " + std::to_string(e0.v));
    RecordProperty("distorted", std::to_string(e1.u) + " " + std::to_string(e1.v));
    const double distortedError = std::hypot(e1.u, e1.v), bound = 1.5 * std::hypot(e0.u, e0.v);
    recordMeasure("Ghia RMS (u, v) combined, distorted 64^2", distortedError, "<", bound,
                  "1.5 x the orthogonal 64^2 mesh's");
    EXPECT_LT(distortedError, bound);
}

TEST(Cavity, GhiaRe100On64CellsWithinOnePercentRms) {
    FlowRun r("cavity", {"mesh.blocks.0.cells=[64,64,1]", "physics.phase1.nu=0.01"});
    double worstContinuity = 0;
    while (r.loop->step()) worstContinuity = std::max(worstContinuity, r.solver->continuityError());
    ASSERT_TRUE(r.solver->steady());

    const GhiaErrors e = ghiaErrors(r, 100);
    const double rmsU = e.u, rmsV = e.v;
    const Vortex vortex = primaryVortex(r.solver->U());
    RecordProperty("psiMin", std::to_string(vortex.psi));
    RecordProperty("vortexCentre", std::to_string(vortex.x) + " " + std::to_string(vortex.y));
    // Ghia: psi_min = -0.103423 at (0.6172, 0.7344) on their 129^2 grid.
    const Vortex ghia = ghiaVortex(100);
    const double psiGhia = ghia.psi, xGhia = ghia.x, yGhia = ghia.y;
    // Ghia's value is good to about 0.1% (its file header) and 64^2 is 0.22% from the Richardson limit (README).
    const double psiTolerance = 0.005 * std::abs(psiGhia);
    recordMeasure("|psi_min - Ghia's|", std::abs(vortex.psi - psiGhia), "<=", psiTolerance,
                  "0.5% of Ghia et al. 1982's psi_min " + std::to_string(psiGhia));
    EXPECT_NEAR(vortex.psi, psiGhia, psiTolerance);
    // Ghia's centre is a point of their 129^2 grid: good to its spacing, 1/128 (its file header).
    const double centreTolerance = 1.0 / 128;
    recordMeasure("|x of the vortex centre - Ghia's|", std::abs(vortex.x - xGhia), "<=", centreTolerance,
                  "Ghia's grid spacing; Ghia et al. 1982: x = " + std::to_string(xGhia));
    EXPECT_NEAR(vortex.x, xGhia, centreTolerance);
    recordMeasure("|y of the vortex centre - Ghia's|", std::abs(vortex.y - yGhia), "<=", centreTolerance,
                  "Ghia's grid spacing; Ghia et al. 1982: y = " + std::to_string(yGhia));
    EXPECT_NEAR(vortex.y, yGhia, centreTolerance);

    recordMeasure("u RMS against Ghia, x = 0.5", rmsU, "<", 0.01, "Ghia et al. 1982, 17 points; 1% of the lid speed");
    EXPECT_LT(rmsU, 0.01);
    recordMeasure("v RMS against Ghia, y = 0.5", rmsV, "<", 0.01, "Ghia et al. 1982, 17 points; 1% of the lid speed");
    EXPECT_LT(rmsV, 0.01);
    // Divergence of the corrected flux per unit volume, against a flux scale of
    // U/L = 1 1/s: at the level of the direct pressure solve.
    recordMeasure("largest continuity error of a step [1/s]", worstContinuity, "<", 1e-9, "the direct pressure solve");
    EXPECT_LT(worstContinuity, 1e-9);
}

// The steady state of the fractional step does not depend on the time step
// once the old flux's departure from the interpolated velocity is carried
// (schemes.ddtCorrection): 16^2 at Re 100, dt 0.02 and 0.005 (lid Courant
// number 0.32 and 0.08), each run until max|dU/dt| / max|U| < 1e-9 1/s.
// Without the correction the face flux keeps a term dt/rho (snGrad p -
// interpolated grad p).S, and the two steady states part by its size.
double steadyStateChange(bool ddtCorrection) {
    std::vector<std::vector<Vec3>> steady;
    for (const char* dt : {"0.02", "0.005"}) {
        FlowRun r("cavity", {"mesh.blocks.0.cells=[16,16,1]", "output.functions=[]", "time.adjustTimeStep=false",
                             std::string("time.deltaT=") + dt, "time.endTime=200", "solvers.steadyTolerance=1e-9",
                             "solvers.U.tolerance=1e-13", std::string("schemes.ddtCorrection=") +
                                 (ddtCorrection ? "true" : "false")});
        r.run();
        EXPECT_TRUE(r.solver->steady()) << "dt " << dt;
        steady.emplace_back(r.solver->U().values().begin(), r.solver->U().values().end());
    }
    double change = 0;
    for (std::size_t c = 0; c < steady[0].size(); ++c) change = std::max(change, (steady[0][c] - steady[1][c]).norm());
    return change;  // in lid-speed units (the lid moves at 1 m/s)
}

TEST(Cavity, SteadyStateDoesNotDependOnTheTimeStep) {
    const double change = steadyStateChange(true);
    recordMeasure("max |U(dt 0.02) - U(dt 0.005)| of the steady 16^2 cavity [lid speeds]", change, "<", 1e-6,
                  "issue 7: a steady state independent of dt");
    EXPECT_LT(change, 1e-6);
}

TEST(Cavity, WithoutTheDdtCorrectionTheSteadyStateMovesWithTheTimeStep) {
    const double change = steadyStateChange(false);
    recordMeasure("max |U(dt 0.02) - U(dt 0.005)|, no ddtCorrection [lid speeds]", change, ">", 1e-2,
                  "the projection's dt h^2 flux term");
    EXPECT_GT(change, 1e-2);
}

}  // namespace
}  // namespace numels::verification
