// The pressure solver changes nothing but the cost: the coarse MARIN 3-D dam
// break (cases/damBreak3D, mesh.refinement 0.5, 6 300 cells) to t = 0.2 s
// with p_rgh by the case's pcg (DIC) and by amg (hypre BoomerAMG), both to a
// normalised residual of 1e-10, gives the same histories: the same steps,
// the probes' pressures, the wave gauge, the water volume, the Courant number
// and the bounds of alpha, each to what a 1e-10 solve leaves (measured:
// pressures 1.5e-7 relative, heights 9e-10 m, Courant 3e-9 relative).
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace numels::verification {
namespace {

struct Histories {
    ReferenceTable solver, pressure, heights;
};

Histories runWith(const std::string& pRgh) {
    TwoPhaseRun r("damBreak3D", {"mesh.refinement=0.5", "time.endTime=0.2", "output.fields=[]",
                                 "solvers.p_rgh.type=" + pRgh, "solvers.p_rgh.tolerance=1e-10"});
    r.loop->run();
    const auto history = r.outputDir / "history";
    return {ReferenceTable::read(history / "solver.csv"), ReferenceTable::read(history / "pressure.csv"),
            ReferenceTable::read(history / "heights.csv")};
}

// max |a - b| over a column, relative to max |a| (absolute where scale = 0).
double difference(const ReferenceTable& a, const ReferenceTable& b, const std::string& column, bool relative) {
    const auto x = a.column(column);
    const auto y = b.column(column);
    EXPECT_EQ(x.size(), y.size()) << column;
    double diff = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
        diff = std::max(diff, std::abs(x[i] - y[i]));
        scale = std::max(scale, std::abs(x[i]));
    }
    return relative ? diff / scale : diff;
}

TEST(DamBreak3D, AmgPressureSolverGivesThePcgHistories) {
    const Histories pcg = runWith("pcg");
    const Histories amg = runWith("amg");
    ASSERT_EQ(pcg.solver.rows.size(), amg.solver.rows.size());
    EXPECT_EQ(difference(pcg.solver, amg.solver, "t [s]", false), 0.0);
    EXPECT_LT(difference(pcg.solver, amg.solver, "Courant", true), 1e-7);
    EXPECT_LT(difference(pcg.solver, amg.solver, "water volume [m3]", true), 1e-12);
    EXPECT_LT(difference(pcg.solver, amg.solver, "alphaMax", false), 1e-7);
    for (const char* p : {"p@0", "p@1", "p@2", "p@3"}) {
        SCOPED_TRACE(p);
        EXPECT_LT(difference(pcg.pressure, amg.pressure, p, true), 2e-6);
    }
    EXPECT_LT(difference(pcg.heights, amg.heights, "h@1 [m]", false), 1e-8);
    // And the amg run converged every solve: its residuals are below the tolerance.
    for (double r : amg.solver.column("p_rgh residual")) EXPECT_LT(r, 1e-10);
}

}  // namespace
}  // namespace numels::verification
