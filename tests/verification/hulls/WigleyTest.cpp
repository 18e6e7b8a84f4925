// cases/wigley on its coarse grid (the hull mesher at refinement 0.35,
// 22 568 cells). Still water must stay still on the hull grid: its layers
// are flat out to the hull through the band, so the balanced p_rgh holds
// the water at rest to round-off, and the hull's pressure force is then
// the buoyancy of the grid's faceted volume (the `forces` and
// `hydrostatics` histories of the same step). And a stream started at
// once past the fixed hull, whose interpolated flux crosses the sloping
// hull faces, is made divergence-free before the first step: with upwind
// alpha (bounded for any divergence-free flux at these Courant numbers)
// alpha stays in [-1e-6, 1 + 1e-6]; without the initial projection it was
// 1.2e-3 above 1 beside the hull after the first step. The atmosphere's
// total pressure is the still air's at the top (p0 = -rho_air g z_top),
// so that it meets the outlet's hydrostatic p_rgh = 0 (with p0 = 0 the air
// at the outlet's top corner ran at 0.03 m/s within 11 steps).
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace numels::verification {
namespace {

const std::vector<std::string> coarse{"mesh.refinement=0.35", "time.endTime=0.006", "output.progressInterval=0"};

std::vector<std::string> with(std::vector<std::string> overrides, const std::vector<std::string>& more) {
    overrides.insert(overrides.end(), more.begin(), more.end());
    return overrides;
}

TEST(WigleyTow, StillWaterStaysStillOnTheHullGridAndTheHullFloatsOnItsBuoyancy) {
    TwoPhaseRun run("wigley", with(coarse, {"initial.U={\"value\":[0,0,0]}",
                                            "boundary.inlet.U={\"type\":\"fixedValue\",\"value\":[0,0,0]}"}));
    run.loop->run();  // with the output: the forces and hydrostatics histories
    double maxSpeed = 0;
    for (const Vec3& u : run.solver->U().values()) maxSpeed = std::max(maxSpeed, u.norm());
    const double minAlpha = run.solver->minAlpha(), maxAlpha = run.solver->maxAlpha();
    std::printf("after %ld steps: max |U| %.3g m/s, alpha [%.3g, 1%+.3g]\n", run.loop->steps(), maxSpeed, minAlpha,
                maxAlpha - 1);
    EXPECT_LT(maxSpeed, 1e-8);
    EXPECT_GE(minAlpha, -1e-9);
    EXPECT_LE(maxAlpha, 1 + 1e-9);

    const auto forces = ReferenceTable::read(run.outputDir / "history" / "resistance.csv");
    const auto hydrostatics = ReferenceTable::read(run.outputDir / "history" / "hydrostatics.csv");
    const double rho = 998.2, g = 9.81;
    const double buoyancy = rho * g * 0.5 * hydrostatics.column("volume [m3]").back();  // the half hull
    const double lift = forces.column("F_z [N]").back();
    std::printf("F_z %.6f N, rho g V/2 %.6f N\n", lift, buoyancy);
    EXPECT_NEAR(lift / buoyancy, 1.0, 1e-4);
}

TEST(WigleyTow, StreamStartedPastTheHullKeepsAlphaBounded) {
    TwoPhaseRun run("wigley", with(coarse, {"schemes.convection.alpha=upwind"}));
    double minAlpha = 0, maxAlpha = 1;
    while (run.loop->step()) {
        minAlpha = std::min(minAlpha, run.solver->minAlpha());
        maxAlpha = std::max(maxAlpha, run.solver->maxAlpha());
    }
    std::printf("alpha [%.3g, 1%+.3g]\n", minAlpha, maxAlpha - 1);
    EXPECT_GE(minAlpha, -1e-6);  // the two-phase mode's bound; without the projection 1 + 1.2e-3
    EXPECT_LE(maxAlpha, 1 + 1e-6);
}

TEST(WigleyTow, FreeInHeaveAndPitchStartsFromTheGridsRestPositionAndKeepsItsPlane) {
    // free.json: the hull towed with heave and pitch free, the mesh moving
    // with it. The hydrostatics function's rest position: the grid's hull is
    // short of the exact volume by dV, so it floats dV / A_wp deeper (to
    // the first order in the waterplane's change: 1 % here).
    TwoPhaseRun run("wigley/free.json", {"mesh.refinement=0.35", "time.endTime=0.012", "output.progressInterval=0"});
    run.loop->run();
    const auto eq = ReferenceTable::read(run.outputDir / "hydrostatics" / "equilibrium.csv");
    const auto h = ReferenceTable::read(run.outputDir / "history" / "hydrostatics.csv");
    const double exactVolume = 4.0 / 9.0 * 4 * 0.4 * 0.25;
    const double deficit = exactVolume - h.column("volume [m3]").front();
    const double expected = deficit / h.column("waterplane area [m2]").front();
    std::printf("rest sinkage %.6f m, dV / A_wp %.6f m\n", eq.column("sinkage [m]").front(), expected);
    EXPECT_NEAR(eq.column("sinkage [m]").front(), expected, 0.02 * expected);
    EXPECT_NEAR(eq.column("volume [m3]").front(), eq.column("mass [kg]").front() / 998.2, 1e-9);
    // Towed along x by the table, heave and pitch free: sway, roll and yaw stay exactly zero.
    const auto body = ReferenceTable::read(run.outputDir / "history" / "hull.csv");
    // The table's first chord: x = U t^2 / (2 ramp) at t = 0.05 s, linear before.
    const double t = body.column("t [s]").back(), U = 1.879, ramp = 1.0, first = 0.05;
    EXPECT_NEAR(body.column("x [m]").back(), t / first * U * first * first / (2 * ramp), 1e-6);  // 6 digits
    for (const char* held : {"y [m]", "roll [deg]", "yaw [deg]"}) EXPECT_EQ(body.column(held).back(), 0.0) << held;
}

}  // namespace
}  // namespace numels::verification
