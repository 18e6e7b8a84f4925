// cases/taylorGreen: the decaying 2-D Taylor-Green vortex on a periodic unit
// square (two cyclic pairs), against its exact solution. Error measure: the
// volume-weighted RMS of |U - U_exact| at the end time, divided by the exact
// RMS speed then.
//  * Spatial order: Re = 100 (nu = 0.01) on 32^2, 64^2, 128^2 at a fixed,
//    small Courant number (dt = 0.1 h, to t = 0.1 s; the long version
//    dt = 0.05 h to t = 0.5 s). Space and time errors have opposite signs
//    here, so at larger dt they cancel and the orders read high (README).
//  * Temporal order: on a fixed 64^2 grid, from successive halvings of dt,
//    so the space error cancels: order = log2(|U_dt - U_dt/2| / |U_dt/2 - U_dt/4|).
//    At Re = 10 (nu = 0.1, to t = 0.1 s) on 64^2, and at Re = 100 (to
//    t = 0.5 s) on 32^2, where the vortex decays slowly and Crank-Nicolson's
//    own dt^2 error is small: there the projection's dt h^2 term in the face
//    flux made the order about 1 until the old flux's departure was carried
//    (schemes.ddtCorrection, algorithm/OldFluxCorrection.hpp).
#pragma once
#include "CaseRunner.hpp"
#include "Record.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace numels::verification {

inline Vec3 exactU(const Vec3& x, double t, double nu) {
    const double k = 2 * std::numbers::pi, f = std::exp(-2 * nu * k * k * t);
    return {-f * std::cos(k * x.x()) * std::sin(k * x.y()), f * std::sin(k * x.x()) * std::cos(k * x.y()), 0.0};
}

struct Result {
    std::vector<Vec3> U;
    std::vector<double> V;
    double error;       ///< relative RMS error against the exact solution
    double divergence;  ///< the largest |net outflow| / V of the last step [1/s]
};

/// `meshOverrides` come first: they may replace the whole block (its cells are then set to n^2).
inline Result run(int n, double dt, const std::string& timeScheme, double nu, double endTime,
                  const std::vector<std::string>& meshOverrides = {}) {
    std::vector<std::string> overrides = meshOverrides;
    for (const std::string& o : std::vector<std::string>{
             "mesh.blocks.0.cells=[" + std::to_string(n) + "," + std::to_string(n) + ",1]",
             "physics.phase1.nu=" + exactNumber(nu), "initial.U.velocity.nu=" + exactNumber(nu),
             "time.adjustTimeStep=false", "time.deltaT=" + exactNumber(dt), "time.endTime=" + exactNumber(endTime),
             "schemes.time=" + timeScheme, "output.functions=[]"})
        overrides.push_back(o);
    FlowRun r("taylorGreen", overrides);
    r.run();
    EXPECT_NEAR(r.solver->time().time(), endTime, 1e-9);
    Result out{{}, r.mesh->geometry().V, 0, r.solver->continuityError()};
    double e2 = 0, u2 = 0;
    for (Index c = 0; c < r.mesh->nCells(); ++c) {
        const Vec3 exact = exactU(r.mesh->geometry().C[c], endTime, nu);
        out.U.push_back(r.solver->U()[c]);
        e2 += (r.solver->U()[c] - exact).squaredNorm() * out.V[c];
        u2 += exact.squaredNorm() * out.V[c];
    }
    out.error = std::sqrt(e2 / u2);
    return out;
}

inline double difference(const Result& a, const Result& b) {
    double e2 = 0, u2 = 0;
    for (std::size_t c = 0; c < a.U.size(); ++c) {
        e2 += (a.U[c] - b.U[c]).squaredNorm() * a.V[c];
        u2 += b.U[c].squaredNorm() * a.V[c];
    }
    return std::sqrt(e2 / u2);
}

// The observed orders between successive grids at dt = dtPerH * h.
inline std::vector<double> spatialOrders(const std::vector<int>& grids, double dtPerH, double endTime,
                                         const std::vector<std::string>& meshOverrides = {},
                                         const std::string& meshName = "") {
    std::vector<double> errors, orders, h;
    double worstDivergence = 0;
    for (int n : grids) {
        const Result r = run(n, dtPerH / n, "CrankNicolson", 0.01, endTime, meshOverrides);
        errors.push_back(r.error);
        h.push_back(1.0 / n);
        worstDivergence = std::max(worstDivergence, r.divergence);
        EXPECT_LT(r.divergence, 1e-9) << n << "^2";
        testing::Test::RecordProperty("error" + std::to_string(n), std::to_string(r.error));
    }
    recordMeasure("largest |net outflow| / V of the last step [1/s]", worstDivergence, "<", 1e-9,
                  "the direct pressure solve");
    std::ostringstream label;
    if (!meshName.empty()) label << meshName << ", ";
    label << "Re 100, Crank-Nicolson, dt = " << dtPerH << " h, t = " << endTime << " s";
    recordCurve("taylorGreenSpace", label.str(), h, errors);
    for (std::size_t i = 1; i < errors.size(); ++i) {
        orders.push_back(std::log2(errors[i - 1] / errors[i]));
        testing::Test::RecordProperty("order" + std::to_string(grids[i - 1]) + "to" + std::to_string(grids[i]),
                                      std::to_string(orders.back()));
    }
    return orders;
}

// The periodic square's grid made non-orthogonal two ways. Skewed: the
// 45-degree parallelogram (0,0), (1,0), (2,1), (1,1), a period of the vortex
// array too (bottom to top is the translation (1, 1)); every face is 45
// degrees non-orthogonal. Distorted: the square's interior points moved by
// the sinusoidal displacement (up to 45 degrees; the sides stay put, so the
// cyclic pairs still match).
inline std::vector<std::string> skewedPeriodicMesh() {
    return {R"(mesh.blocks.0={"vertices": [[0, 0, 0], [1, 0, 0], [2, 1, 0], [1, 1, 0],
                                          [0, 0, 0.1], [1, 0, 0.1], [2, 1, 0.1], [1, 1, 0.1]],
              "patches": {"x-": "left", "x+": "right", "y-": "bottom", "y+": "top",
                          "z-": "frontAndBack", "z+": "frontAndBack"}})"};
}
inline std::vector<std::string> distortedPeriodicMesh() {
    return {R"(mesh.displacement={"type": "sinusoidal", "amplitude": 0.08})"};
}

// Records the observed spatial order between grids[i - 1] and grids[i] (orders[i - 1]).
inline void recordSpatialOrder(const std::vector<int>& grids, std::size_t i, double order,
                               const std::string& comparison, double tolerance) {
    recordMeasure("observed order, " + std::to_string(grids[i - 1]) + "^2 to " + std::to_string(grids[i]) + "^2",
                  order, comparison, tolerance, "second order (exact solution)");
}

struct TemporalSeries {
    double nu = 0.1, endTime = 0.1;
    std::vector<double> deltaT{0.02, 0.01, 0.005};  ///< three steps, each half the one before
    std::vector<std::string> overrides{};
    std::string label = "Re 10";
};

inline double temporalOrder(const std::string& timeScheme, int n, const TemporalSeries& series = {}) {
    std::vector<Result> runs;
    for (double dt : series.deltaT) {
        std::vector<std::string> overrides = series.overrides;
        runs.push_back(run(n, dt, timeScheme, series.nu, series.endTime, overrides));
    }
    const double e1 = difference(runs[0], runs[1]), e2 = difference(runs[1], runs[2]);
    const double order = std::log2(e1 / e2);
    testing::Test::RecordProperty("temporalDifferences", std::to_string(e1) + " " + std::to_string(e2));
    testing::Test::RecordProperty("temporalOrder", std::to_string(order));
    recordCurve("taylorGreenTime", timeScheme + ", " + series.label + ", " + std::to_string(n) + "^2",
                {series.deltaT[0], series.deltaT[1]}, {e1, e2});
    return order;
}

}  // namespace numels::verification
