// The forces function object on cases/channel (plane Poiseuille flow, Re = 20,
// 20 cells across) with water's density, rho = 1000 (the same flow; p in Pa
// and mu = rho nu = 50 Pa s scale by rho), and the walls split at x = 4 and 8
// so that one wall patch lies where the flow is fully developed. There the
// walls carry along +x (the flow drags them downstream)
//   the pressure drop:  -dp/dx L H depth        (the section's momentum balance)
//   the exact shear:    mu 4 u_max / H * 2 L depth = 50 * 6 * 0.8 = 240 N
// and about a centre on the lower wall the top wall's half gives M_z = -H F_x / 2.
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace numels::verification {
namespace {

constexpr double rho = 1000, mu = rho * 0.05, H = 1, depth = 0.1, L = 4, uMax = 1.5;

// The mean cell pressure over the column of cells whose centres are nearest x.
double columnPressure(const FlowRun& r, double x) {
    const auto& C = r.mesh->geometry().C;
    double nearest = 1e300;
    for (Index c = 0; c < r.mesh->nCells(); ++c) nearest = std::min(nearest, std::abs(C[c].x() - x));
    double sum = 0;
    int n = 0;
    for (Index c = 0; c < r.mesh->nCells(); ++c)
        if (std::abs(C[c].x() - x) < nearest + 1e-9) sum += r.solver->p()[c], ++n;
    return sum / n;
}

TEST(ChannelForces, DevelopedWallShearBalancesThePressureDropAndMatchesPoiseuille) {
    // One block of 20 cells a metre along x, its two sides one wall patch.
    auto block = [](int from, int to, const std::string& ends, const std::string& wall) {
        return R"({"min": [)" + std::to_string(from) + R"(, 0, 0], "max": [)" + std::to_string(to) +
               R"(, 1, 0.1], "cells": [)" + std::to_string(20 * (to - from)) + R"(, 20, 1], "patches": {)" + ends +
               R"("y-": ")" + wall + R"(", "y+": ")" + wall + R"(", "z-": "frontAndBack", "z+": "frontAndBack"}})";
    };
    FlowRun r("channel",
              {"mesh.blocks=[" + block(0, 4, R"("x-": "inlet", )", "entryWalls") + ", " + block(4, 8, "", "walls") +
                   ", " + block(8, 10, R"("x+": "outlet", )", "exitWalls") + "]",
               R"(mesh.patches={"inlet": {"type": "patch"}, "outlet": {"type": "patch"}, "entryWalls": {"type": "wall"},
                  "walls": {"type": "wall"}, "exitWalls": {"type": "wall"}, "frontAndBack": {"type": "empty"}})",
               R"(boundary={"inlet": {"U": {"type": "fixedValue", "value": [1, 0, 0]}, "p": "zeroGradient"},
                  "outlet": {"U": "zeroGradient", "p": {"type": "fixedValue", "value": 0}},
                  ".*[wW]alls": {"U": "noSlip", "p": "zeroGradient"}})",
               "physics.phase1.rho=" + exactNumber(rho),
               R"(output.functions=[{"type": "forces", "name": "developed", "patches": ["walls"],
                  "centreOfRotation": [6, 0, 0.05]}])"});
    r.loop->run();  // as `numels run` does: function objects write their histories
    const auto forces = ReferenceTable::read(r.outputDir / "history" / "developed.csv");
    auto last = [&](const std::string& column) { return forces.column(column).back(); };
    const double Fv = last("Fv_x [N]");

    // The cell columns next to x = 4 and 8; p is linear in x there.
    const double x0 = 4.025, x1 = 7.975;
    const double dpdx = (columnPressure(r, x1) - columnPressure(r, x0)) / (x1 - x0);
    const double pressureDrop = -dpdx * L * H * depth;
    // The walls hold the section's fluid against its pressure drop: the
    // discrete balance holds to the run's steady tolerance (dU/dt / |U| < 1e-5;
    // 2.4e-7 relative measured).
    EXPECT_NEAR(Fv, pressureDrop, 1e-5 * pressureDrop);
    // Against Poiseuille: the solution's own error, 0.5 % on 20 cells (ChannelTest).
    const double exact = mu * 4 * uMax / H * 2 * L * depth;
    EXPECT_NEAR(Fv, exact, 0.0075 * exact);
    // Only the walls' pressure, normal to them: none along x, and the two walls' cancel.
    EXPECT_EQ(last("Fp_x [N]"), 0.0);
    const double onOneWall = columnPressure(r, x0) * L * depth;
    EXPECT_LT(std::abs(last("Fp_y [N]")), 1e-11 * onOneWall);
    // About a centre on the lower wall only the top wall's shear has an arm;
    // the walls share the load as symmetrically as the solvers' tolerance lets them (3e-10 measured).
    EXPECT_NEAR(last("Mv_z [N m]"), -H * Fv / 2, 1e-8 * Fv);
    RecordProperty("wallShearForce", exactNumber(Fv));
    RecordProperty("pressureDropForce", exactNumber(pressureDrop));
}

}  // namespace
}  // namespace numels::verification
