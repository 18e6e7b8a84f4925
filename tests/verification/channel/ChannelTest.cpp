// Plane Poiseuille flow in cases/channel (inlet fixedValue U, outlet fixed p
// with zeroGradient U, Re = 20): the fully developed profile, centreline
// speed and pressure gradient against the exact solution u = 6 U y (H - y) / H^2,
// u_max = 1.5 U, dp/dx = -12 rho nu U / H^2 = -0.6 Pa/m; and the outlet velocity
// carrying the inlet's volume flux. The projection's boundary flux used to see the
// predicted velocity with the old pressure gradient still in it at the
// outlet, so the outlet carried 0.987 of the inlet flux at Co 1 (and a
// Δt-dependent shortfall); now the balance is the pressure solver's tolerance.
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace numels::verification {
namespace {

struct ChannelResult {
    double uMax, dpdx, profileRms, fluxImbalance;
};

ChannelResult runChannel(const std::string& courant, int across = 10) {
    FlowRun r("channel", {"mesh.blocks.0.cells=[" + std::to_string(10 * across) + "," + std::to_string(across) + ",1]",
                          "time.maxCourant=" + courant, "output.functions=[]"});
    r.run();
    const auto& mesh = *r.mesh;
    const auto& U = r.solver->U();
    // Profile at x = 8 (fully developed: the entry length is about 0.05 Re H = 1 m).
    std::vector<Vec3> points;
    std::vector<double> exact;
    for (int i = 1; i < 20; ++i) {
        const double y = i / 20.0;
        points.emplace_back(8.0, y, 0.05);
        exact.push_back(6.0 * y * (1.0 - y));
    }
    const auto u = sampleComponent(U, 0, points);
    double sum = 0;
    for (std::size_t i = 0; i < u.size(); ++i) sum += (u[i] - exact[i]) * (u[i] - exact[i]);
    const auto centre = sampleComponent(U, 0, {Vec3(8.0, 0.5, 0.05)});
    // dp/dx from the cell values along the centreline between x = 6 and 8.
    const auto& p = r.solver->p();
    const Vec3 a(6.0, 0.5, 0.05), b(8.0, 0.5, 0.05);
    double pa = 0, pb = 0, xa = 0, xb = 0, da = 1e300, db = 1e300;
    for (Index c = 0; c < mesh.nCells(); ++c) {
        const Vec3& x = mesh.geometry().C[c];
        if ((x - a).norm() < da) da = (x - a).norm(), pa = p[c], xa = x.x();
        if ((x - b).norm() < db) db = (x - b).norm(), pb = p[c], xb = x.x();
    }
    // The inlet's face flux against what the outlet's velocity carries (its
    // zeroGradient face values: the last column of cells), as a user sees it.
    double in = 0, out = 0;
    const auto& flux = r.solver->flux();
    for (const auto& patch : mesh.patches())
        for (Index f = patch.start; f < patch.start + patch.size; ++f) {
            if (patch.name == "inlet") in -= flux[f];
            if (patch.name == "outlet") out += U.boundaryFaceValue(f).dot(mesh.geometry().Sf[f]);
        }
    return {centre[0], (pb - pa) / (xb - xa), std::sqrt(sum / static_cast<double>(u.size())), std::abs(out - in) / in};
}

TEST(Channel, FullyDevelopedFlowMatchesPoiseuille) {
    const ChannelResult r = runChannel("1", 10), fine = runChannel("1", 20);
    for (const auto* x : {&r, &fine}) {
        // 10 and 20 cells across a parabola: a second-order error of about (h/H)^2 / 12 of u_max.
        EXPECT_NEAR(x->uMax, 1.5, 0.005 * 1.5);
        // The outlet passes the inlet's flux to the pressure solver's tolerance (cholmod: round-off).
        EXPECT_LT(x->fluxImbalance, 1e-10);
    }
    // The wall shear, and so dp/dx, is second order: 2.0 % off on 10 cells, 0.5 % on 20 (measured).
    EXPECT_NEAR(r.dpdx, -0.6, 0.025 * 0.6);
    EXPECT_NEAR(fine.dpdx, -0.6, 0.0075 * 0.6);
    EXPECT_GT((r.dpdx + 0.6) / (fine.dpdx + 0.6), 3.0);
    // The profile sampled across (cell value plus gradient; wall cells limit it
    // to h^2 u''/8 ~ 0.015 on 10 cells): second order, at least 1.6 observed.
    EXPECT_LT(fine.profileRms, 0.005);
    EXPECT_GT(r.profileRms / fine.profileRms, 3.0) << r.profileRms << " " << fine.profileRms;
    RecordProperty("profileRms10", std::to_string(r.profileRms));
    RecordProperty("profileRms20", std::to_string(fine.profileRms));
    RecordProperty("dpdx20", std::to_string(fine.dpdx));
    RecordProperty("uMax20", std::to_string(fine.uMax));
}

TEST(Channel, OutletFluxBalanceDoesNotDependOnTheTimeStep) {
    const ChannelResult coarse = runChannel("1"), fine = runChannel("0.25");
    EXPECT_LT(fine.fluxImbalance, 1e-10);
    EXPECT_LT(coarse.fluxImbalance, 1e-10);
    EXPECT_NEAR(coarse.dpdx, fine.dpdx, 1e-3 * 0.6);
}

// Flow drawn in through an open end whose pressure is inletOutlet (p = 0
// where flow enters): that condition fixes the level of p, so no reference
// cell may be pinned on top of it. Pinned, the reference cell's row no longer
// states continuity: the continuity error there was of order 1 1/s.
TEST(Channel, AnInletOutletPressureFixesTheLevel) {
    FlowRun r("channel", {"mesh.blocks.0.cells=[40,8,1]", "time.endTime=0.5", "solvers.steadyTolerance=0",
                          R"(boundary.inlet={"U":"zeroGradient","p":{"type":"inletOutlet","inletValue":0}})",
                          R"(boundary.outlet={"U":{"type":"fixedValue","value":[1,0,0]},"p":"zeroGradient"})",
                          "output.functions=[]"});
    r.run();
    EXPECT_LT(r.solver->continuityError(), 1e-9);
    // Downstream of an open inflow at p = 0 the pressure falls: negative everywhere.
    double highest = -1e300;
    for (Index c = 0; c < r.mesh->nCells(); ++c) highest = std::max(highest, r.solver->p()[c]);
    EXPECT_LT(highest, 0.0);
}

}  // namespace
}  // namespace numels::verification
