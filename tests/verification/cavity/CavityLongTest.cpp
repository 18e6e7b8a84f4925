// cases/cavity at Re = 1000 on 128^2 (label long, about three minutes): against
// Ghia, Ghia & Shin (1982). Tolerances: u and v RMS below 0.02 of the lid
// speed (a second-order code agrees to 0.01-0.02 at Re = 1000:
// tests/verification/data/README.md); the primary vortex within 3% of Ghia's
// psi_min and within one cell of its centre. The run stops at t = 60 s: on
// 128^2 max|dU/dt| / max|U| levels off near 1e-4 1/s instead of reaching the
// case's 1e-6, and the Ghia differences at t = 50 s and 200 s agree to two
// digits (cases/cavity/README.md); the test asserts the change is below 1e-3.
#include "GhiaComparison.hpp"
#include "Record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace numels::verification {
namespace {

TEST(CavityLong, GhiaRe1000On128Cells) {
    FlowRun r("cavity", {"mesh.blocks.0.cells=[128,128,1]", "physics.phase1.nu=0.001", "time.endTime=60",
                         "output.functions=[]"});
    r.run();
    recordMeasure("max|dU/dt| / max|U| at the end [1/s]", r.solver->relativeChange(), "<", 1e-3, "a settled flow");
    EXPECT_LT(r.solver->relativeChange(), 1e-3);
    const GhiaErrors e = ghiaErrors(r, 1000);
    const Vortex vortex = primaryVortex(r.solver->U()), ghia = ghiaVortex(1000);
    RecordProperty("ghiaRms", std::to_string(e.u) + " " + std::to_string(e.v));
    RecordProperty("psiMin", std::to_string(vortex.psi) + " at " + std::to_string(vortex.x) + " " + std::to_string(vortex.y));
    recordMeasure("u RMS against Ghia, x = 0.5, Re 1000", e.u, "<", 0.02, "Ghia et al. 1982, 17 points; 2% of the lid speed");
    EXPECT_LT(e.u, 0.02);
    recordMeasure("v RMS against Ghia, y = 0.5, Re 1000", e.v, "<", 0.02, "Ghia et al. 1982, 17 points; 2% of the lid speed");
    EXPECT_LT(e.v, 0.02);
    recordMeasure("|psi_min - Ghia's|, Re 1000", std::abs(vortex.psi - ghia.psi), "<=", 0.03 * std::abs(ghia.psi),
                  "3% of Ghia et al. 1982's psi_min " + std::to_string(ghia.psi));
    EXPECT_NEAR(vortex.psi, ghia.psi, 0.03 * std::abs(ghia.psi));
    recordMeasure("|x of the vortex centre - Ghia's|, Re 1000", std::abs(vortex.x - ghia.x), "<=", 1.0 / 128, "one cell");
    EXPECT_NEAR(vortex.x, ghia.x, 1.0 / 128);
    recordMeasure("|y of the vortex centre - Ghia's|, Re 1000", std::abs(vortex.y - ghia.y), "<=", 1.0 / 128, "one cell");
    EXPECT_NEAR(vortex.y, ghia.y, 1.0 / 128);
}

// Grid self-convergence of psi_min at Re = 100 (cases/cavity/README.md): the
// differences 32^2 -> 64^2 -> 128^2 fall at second order, and the Richardson
// limit of 64^2 and 128^2 agrees with Ghia's psi_min to Ghia's own accuracy.
TEST(CavityLong, PsiMinSelfConvergesAtSecondOrderAtRe100) {
    std::vector<double> psi;
    for (int n : {32, 64, 128}) {
        FlowRun r("cavity", {"mesh.blocks.0.cells=[" + std::to_string(n) + "," + std::to_string(n) + ",1]",
                             "physics.phase1.nu=0.01", "output.functions=[]"});
        r.run();
        ASSERT_TRUE(r.solver->steady()) << n << "^2";
        psi.push_back(primaryVortex(r.solver->U()).psi);
        RecordProperty("psiMin" + std::to_string(n), std::to_string(psi.back()));
    }
    const double order = std::log2(std::abs(psi[1] - psi[0]) / std::abs(psi[2] - psi[1]));
    // The scheme is second order; 10% below it, as the Taylor-Green tests allow.
    recordMeasure("observed order of psi_min, 32^2, 64^2, 128^2", order, ">=", 1.8, "second order, less 10%");
    EXPECT_GE(order, 1.8);
    const double richardson = psi[2] + (psi[2] - psi[1]) / 3.0;  // the formal order 2
    const double ghia = ghiaVortex(100).psi;
    // Ghia's psi_min is a 129^2 grid value, good to about 1e-3 relative (data/ghia1982_primary_vortex.csv).
    recordMeasure("|Richardson psi_min(64^2, 128^2) - Ghia's|, Re 100", std::abs(richardson - ghia), "<=",
                  1e-3 * std::abs(ghia), "Ghia et al. 1982's own accuracy, 0.1%");
    EXPECT_NEAR(richardson, ghia, 1e-3 * std::abs(ghia));
}

}  // namespace
}  // namespace numels::verification
