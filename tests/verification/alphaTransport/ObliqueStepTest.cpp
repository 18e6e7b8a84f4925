// cases/obliqueStep: a step carried at 45 degrees to the grid; against the
// exact steady step, the L1 error sum |alpha - exact| V / sum V orders
// upwind > Gamma > CICSAM (the compressive scheme keeps the step sharpest);
// CICSAM's implicit iterations stay few a step and alpha within [0, 1].
#include "CaseRunner.hpp"
#include "ObliqueStepExact.hpp"
#include "Record.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace numels::verification {
namespace {

double obliqueStepL1(const std::string& scheme, int n) {
    const std::string cells = "[" + std::to_string(n) + "," + std::to_string(n) + ",1]";
    AlphaRun r("obliqueStep", {"mesh.blocks.0.cells=" + cells, "schemes.convection.alpha=" + scheme});
    r.run();
    const auto exact = obliqueStepExact(*r.mesh, 45.0);
    const auto& V = r.mesh->geometry().V;
    double err = 0, vol = 0;
    for (Index c = 0; c < r.mesh->nCells(); ++c) {
        err += std::abs(r.solver->alpha()[c] - exact[c]) * V[c];
        vol += V[c];
    }
    return err / vol;
}

TEST(ObliqueStep, ErrorOrdersUpwindAboveGammaAboveCicsam) {
    const double upwind = obliqueStepL1("upwind", 64);
    const double gamma = obliqueStepL1("Gamma", 64);
    const double cicsam = obliqueStepL1("CICSAM", 64);
    std::ostringstream trace;
    trace << "L1 upwind " << upwind << ", Gamma " << gamma << ", CICSAM " << cicsam;
    SCOPED_TRACE(trace.str());
    recordMeasure("L1 error of upwind, 64^2", upwind, ">", gamma, "L1 error of Gamma");
    EXPECT_GT(upwind, gamma);
    recordMeasure("L1 error of Gamma, 64^2", gamma, ">", cicsam, "L1 error of CICSAM");
    EXPECT_GT(gamma, cicsam);
}

// The case as it is on 128^2 (CICSAM, Crank-Nicolson, Co = 0.5, iterations
// to 1e-6). The plain iteration from alpha^n took 4.6 a step on the mean and
// up to 50, and let alpha reach -1.9e-6 in the first steps; mixed from the
// explicit step, and stopped only when no cell the iterations still move is
// out of [0, 1] by more than 3e-7, it takes at most 4 on the mean and 6 in a
// step (measured 2.0 and 6: the most where the front enters a new column of
// cells), alpha stays within 1e-6 of [0, 1] in every step (measured -4.7e-7,
// 1 + 3.0e-8) and at the end within the plain iteration's -4e-11,
// 1 + 2.2e-9 (now -5e-15, 1 + 2e-14; cases/obliqueStep/README.md).
TEST(ObliqueStep, CicsamIteratesAtMostFourTimesAStepOnTheMeanAndStaysBounded) {
    AlphaRun r("obliqueStep", {"mesh.blocks.0.cells=[128,128,1]"});
    long steps = 0, iterations = 0;
    int most = 0;
    double lowest = 1e300, highest = -1e300;
    while (r.loop->step()) {
        ++steps;
        iterations += r.solver->lastIterations();
        most = std::max(most, r.solver->lastIterations());
        const auto a = r.solver->alpha().values();
        lowest = std::min(lowest, *std::min_element(a.begin(), a.end()));
        highest = std::max(highest, *std::max_element(a.begin(), a.end()));
    }
    ASSERT_GT(steps, 0);
    const double mean = static_cast<double>(iterations) / static_cast<double>(steps);
    recordMeasure("mean alpha iterations a step, 128^2", mean, "<=", 4, "the issue's target");
    EXPECT_LE(mean, 4.0);
    recordMeasure("most alpha iterations in a step, 128^2", most, "<=", 6, "the front entering a new column of cells");
    EXPECT_LE(most, 6);
    recordMeasure("smallest alpha in any step, 128^2", lowest, ">=", -1e-6, "the iterations' tolerance");
    EXPECT_GE(lowest, -1e-6);
    recordMeasure("largest alpha - 1 in any step, 128^2", highest - 1.0, "<=", 1e-6, "the iterations' tolerance");
    EXPECT_LE(highest - 1.0, 1e-6);
    const auto a = r.solver->alpha().values();
    const double endLowest = *std::min_element(a.begin(), a.end()), endHighest = *std::max_element(a.begin(), a.end());
    recordMeasure("smallest alpha at the end, 128^2", endLowest, ">=", -1e-10, "the plain iteration's -4e-11, with margin");
    EXPECT_GE(endLowest, -1e-10);
    recordMeasure("largest alpha - 1 at the end, 128^2", endHighest - 1.0, "<=", 1e-8, "the plain iteration's 2.2e-9, with margin");
    EXPECT_LE(endHighest - 1.0, 1e-8);
}

}  // namespace
}  // namespace numels::verification
