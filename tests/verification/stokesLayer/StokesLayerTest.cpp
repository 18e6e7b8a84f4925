// Stokes' second problem (cases/stokesLayer): a plate oscillating in its own
// plane, u(0, t) = sin(2 pi t / 1 s), a time-dependent boundary value.
// 1. Crank-Nicolson's temporal order from self-convergence (max |U|
//    differences over fixed steps 0.02, 0.01, 0.005, 0.0025 s to t = 0.5 s):
//    >= 1.8 (measured 2.00; with the old-time half taking the boundary values
//    of t^n+1, as it did, it was 1.00), and about 1 for Euler (0.99).
// 2. After 5 periods, the velocity against the periodic exact solution
//    u = exp(-k y) sin(w t - k y), k = sqrt(w / 2 nu).
#include "CaseRunner.hpp"
#include "Record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace numels::verification {
namespace {

std::vector<Vec3> runLid(const std::string& timeScheme, double dt) {
    FlowRun r("stokesLayer", {"schemes.time=" + timeScheme, "time.deltaT=" + exactNumber(dt), "time.endTime=0.5",
                              "time.writeInterval=0.5", "output.functions=[]"});
    r.run();
    return {r.solver->U().values().begin(), r.solver->U().values().end()};
}

double maxDifference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
    return d;
}

std::vector<double> orders(const std::string& timeScheme) {
    std::vector<std::vector<Vec3>> U;
    for (double dt : {0.02, 0.01, 0.005, 0.0025}) U.push_back(runLid(timeScheme, dt));
    std::vector<double> differences, out;
    for (std::size_t i = 0; i + 1 < U.size(); ++i) differences.push_back(maxDifference(U[i], U[i + 1]));
    for (std::size_t i = 0; i < differences.size(); ++i)
        ::testing::Test::RecordProperty("difference" + std::to_string(i), std::to_string(differences[i]));
    for (std::size_t i = 0; i + 1 < differences.size(); ++i) out.push_back(std::log2(differences[i] / differences[i + 1]));
    return out;
}

TEST(StokesLayer, CrankNicolsonIsSecondOrderInTime) {
    const auto p = orders("CrankNicolson");
    for (std::size_t i = 0; i < p.size(); ++i) {
        RecordProperty("order" + std::to_string(i), std::to_string(p[i]));
        EXPECT_GE(p[i], 1.8) << "pair " << i;
    }
}

TEST(StokesLayer, EulerIsFirstOrderInTime) {
    const auto p = orders("Euler");
    for (std::size_t i = 0; i < p.size(); ++i) {
        RecordProperty("order" + std::to_string(i), std::to_string(p[i]));
        EXPECT_NEAR(p[i], 1.0, 0.15) << "pair " << i;
    }
}

// u along the plate normal after five periods, one value a row of cells (two
// cells across the periodic x direction, the fewest a cyclic pair allows).
std::vector<double> profileAfterFivePeriods(int cells) {
    FlowRun r("stokesLayer", {"mesh.blocks.0.cells=[2," + std::to_string(cells) + ",1]", "output.functions=[]"});
    r.run();
    EXPECT_DOUBLE_EQ(r.solver->time().time(), 5.0);
    std::vector<double> u(cells);
    for (Index c = 0; c < r.mesh->nCells(); ++c)
        u[static_cast<std::size_t>(r.mesh->geometry().C[c].y() * cells)] = r.solver->U()[c].x();
    return u;
}

// Largest difference between a profile and the next finer one, whose pairs
// of cells average to the coarse cell's centre value to second order.
double difference(const std::vector<double>& coarse, const std::vector<double>& fine) {
    double d = 0;
    for (std::size_t j = 0; j < coarse.size(); ++j)
        d = std::max(d, std::abs(coarse[j] - 0.5 * (fine[2 * j] + fine[2 * j + 1])));
    return d;
}

TEST(StokesLayer, MatchesTheExactOscillationAndConvergesAtSecondOrder) {
    const auto u40 = profileAfterFivePeriods(40), u80 = profileAfterFivePeriods(80), u160 = profileAfterFivePeriods(160);
    // Against the periodic solution: what remains of the start from rest
    // (it decays as about t^-1/2: 0.85 % at 5 periods, 0.48 % at 20 on 80 cells)
    // plus the grid error; 1.27 % measured on 40 cells (4 a layer thickness).
    const double nu = 0.0314159265358979, w = 2.0 * std::numbers::pi, k = std::sqrt(w / (2.0 * nu));
    double worst = 0;
    for (std::size_t j = 0; j < u40.size(); ++j) {
        const double y = (static_cast<double>(j) + 0.5) / 40.0;
        worst = std::max(worst, std::abs(u40[j] - std::exp(-k * y) * std::sin(w * 5.0 - k * y)));
    }
    RecordProperty("maxErrorAgainstPeriodic40", std::to_string(worst));
    EXPECT_LT(worst, 0.015);
    // The grids converge to the same start-up solution at second order.
    const double order = std::log2(difference(u40, u80) / difference(u80, u160));
    RecordProperty("spatialOrder", std::to_string(order));
    EXPECT_GT(order, 1.8);
}

// 3. The same kind of time-dependent boundary value where the pressure
//    matters: the 32^2 cavity at Re 100 whose lid starts smoothly from rest,
//    u = (1 - cos(2 pi t / 1 s)) / 2, to t = 0.5 s over fixed steps 0.01 ...
//    0.00125 s; RMS differences of U between successive halvings. While the
//    projection set the face flux's departure from the interpolated velocity
//    afresh each step, Crank-Nicolson's order read 0.4 here (measured:
//    differences 1.9e-3, 1.5e-3, 1.1e-3); carrying it (schemes.ddtCorrection,
//    algorithm/OldFluxCorrection.hpp) gives 9.4e-6, 2.3e-6, 5.7e-7: 2.03, 2.01.
std::vector<double> oscillatingLidDifferences(bool ddtCorrection) {
    std::vector<std::vector<Vec3>> U;
    for (double dt : {0.01, 0.005, 0.0025, 0.00125}) {
        FlowRun r("cavity", {"mesh.blocks.0.cells=[32,32,1]", "output.functions=[]", "time.adjustTimeStep=false",
                             "time.deltaT=" + exactNumber(dt), "time.endTime=0.5", "time.writeInterval=0.5",
                             "solvers.steadyTolerance=0", "solvers.U.tolerance=1e-13",
                             R"(boundary.lid.U={"type": "oscillatingFixedValue", "mean": [0.5, 0, 0],
                                                "amplitude": [0.5, 0, 0], "period": 1, "phase": -90})",
                             std::string("schemes.ddtCorrection=") + (ddtCorrection ? "true" : "false")});
        r.run();
        U.emplace_back(r.solver->U().values().begin(), r.solver->U().values().end());
    }
    std::vector<double> out;
    for (std::size_t i = 0; i + 1 < U.size(); ++i) {
        double d = 0;
        for (std::size_t c = 0; c < U[i].size(); ++c) d += (U[i][c] - U[i + 1][c]).squaredNorm();
        out.push_back(std::sqrt(d / static_cast<double>(U[i].size())));
    }
    return out;
}

TEST(OscillatingLid, CrankNicolsonIsSecondOrderInTimeInTheCavity) {
    const auto d = oscillatingLidDifferences(true);
    for (std::size_t i = 0; i + 1 < d.size(); ++i) {
        const double order = std::log2(d[i] / d[i + 1]);
        RecordProperty("order" + std::to_string(i), std::to_string(order));
        recordMeasure("observed order in time, oscillating-lid cavity, pair " + std::to_string(i), order, ">=", 1.8,
                      "second order (self-convergence)");
        EXPECT_GE(order, 1.8) << i;
    }
}

TEST(OscillatingLid, WithoutTheDdtCorrectionTheOrderIsBelowOne) {
    const auto d = oscillatingLidDifferences(false);
    const double order = std::log2(d[1] / d[2]);
    recordMeasure("observed order in time, oscillating-lid cavity, no ddtCorrection", order, "<", 1.0,
                  "the dt h^2 term of the projection's flux dominates");
    EXPECT_LT(order, 1.0);
}

}  // namespace
}  // namespace numels::verification
