// The 30 deg wedge of cases/wedgeEntry (2-D, half-breadth 0.25 m to the
// knuckles, the mesh moving with it) entering calm water at a prescribed
// constant 6.15 m/s, gravity negligible (V^2 / (g c) > 30). Wetting starts
// at t0 = 4 mm / V. Against the two classical bounds of the similarity flow,
// from the added mass of a flat plate of half-width c, F = d/dt (rho pi c^2 / 2 V):
//   von Karman, c = V tau / tan(beta):            F / (rho V^3 tau) = pi / tan^2(beta)        = 9.42
//   Wagner, c = (pi / 2) V tau / tan(beta):       F / (rho V^3 tau) = pi^3 / (4 tan^2(beta))  = 23.25
// the force per metre and the wetted half-width (where the pressure along
// the wall peaks, the spray root) lie between them at every write time from
// 2 ms after contact (before that the wetted width spans few cells).
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

// A namespace of its own: test files compile in batches (tests/CMakeLists.txt).
namespace numels::verification::wedgeEntry {
namespace {

constexpr double speed = 6.15, rhoWater = 998.2, span = 0.01, keel = 0.004;

std::vector<std::vector<double>> readRows(const std::filesystem::path& file,
                                          std::vector<std::string>* header = nullptr) {
    std::ifstream in(file);
    std::string line, cell;
    std::getline(in, line);
    if (header)
        for (std::stringstream s(line); std::getline(s, cell, ',');) header->push_back(cell);
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        std::vector<double> row;
        for (std::stringstream s(line); std::getline(s, cell, ',');) row.push_back(std::stod(cell));
        rows.push_back(row);
    }
    return rows;
}

TEST(WedgeEntry, AtConstantSpeedForceAndWettedWidthLieBetweenVonKarmanAndWagner) {
    // Pressure along the right-hand face, 1 mm off it (mesh coordinates move with the wedge).
    const double beta = std::numbers::pi / 6, n = 0.001;
    const Vec3 normal(std::sin(beta), 0, -std::cos(beta));
    const Vec3 start = Vec3(0, span / 2, keel) + n * normal;
    const Vec3 end = Vec3(0.25, span / 2, keel + 0.25 * std::tan(beta)) + n * normal;
    const auto point = [](const Vec3& p) {
        return "[" + exactNumber(p.x()) + "," + exactNumber(p.y()) + "," + exactNumber(p.z()) + "]";
    };
    TwoPhaseRun run("wedgeEntry",
                    {R"(bodies.0.motion={"type":"prescribed","heave":{"type":"constantVelocity","velocity":-6.15}})",
                     "time.endTime=0.0071", "time.writeInterval=0.001",
                     R"(output.functions=[{"type":"lineSample","name":"wall","fields":["p"],"start":)" + point(start) +
                         R"(,"end":)" + point(end) + R"(,"nPoints":251}])"});
    run.loop->run();
    const double t0 = keel / speed, tanBeta = std::tan(beta), pi = std::numbers::pi;
    const double vonKarman = pi / (tanBeta * tanBeta), wagner = pi * pi * pi / (4 * tanBeta * tanBeta);

    // The force per metre from the body's history, at every step past 2 ms.
    std::vector<std::string> columns;
    const auto history = readRows(run.outputDir / "history" / "wedge.csv", &columns);
    const auto fz = static_cast<std::size_t>(std::find(columns.begin(), columns.end(), "Fz [N]") - columns.begin());
    ASSERT_LT(fz, columns.size());
    int checked = 0;
    for (const auto& r : history) {
        const double tau = r[0] - t0;
        if (tau < 0.002) continue;
        const double coefficient = r[fz] / span / (rhoWater * std::pow(speed, 3) * tau);
        EXPECT_GT(coefficient, vonKarman) << "t = " << r[0];
        EXPECT_LT(coefficient, wagner) << "t = " << r[0];
        ++checked;
    }
    EXPECT_GT(checked, 50);

    // The spray root: where the wall pressure peaks, as a multiple of V tau / tan(beta).
    int samples = 0;
    for (const auto& entry : std::filesystem::directory_iterator(run.outputDir / "wall")) {
        // output/wall/wall_<time>.csv
        const std::string stem = entry.path().stem().string();
        if (entry.path().extension() != ".csv" || stem.rfind("wall_", 0) != 0) continue;
        const std::string time = stem.substr(5);
        const double tau = std::stod(time) - t0;
        if (tau < 0.002) continue;
        std::vector<std::string> header;
        const auto rows = readRows(entry.path(), &header);
        const auto x = static_cast<std::size_t>(std::find(header.begin(), header.end(), "x [m]") - header.begin());
        const auto p = static_cast<std::size_t>(std::find(header.begin(), header.end(), "p") - header.begin());
        ASSERT_LT(std::max(x, p), header.size());
        const auto peak =
            std::max_element(rows.begin(), rows.end(), [&](const auto& a, const auto& b) { return a[p] < b[p]; });
        const double width = (*peak)[x] / (speed * tau / tanBeta);
        RecordProperty("wettedWidth_" + time, std::to_string(width));
        EXPECT_GT(width, 1.0) << "von Karman's, at t = " << time;
        EXPECT_LT(width, pi / 2) << "Wagner's, at t = " << time;
        ++samples;
    }
    EXPECT_GE(samples, 5);
}

TEST(WedgeEntry, CicsamStaysBoundedThroughTheImpact) {
    // The free-falling wedge of the case with CICSAM in place of its HRIC:
    // without the bounding limiter of the alpha flux (AlphaFluxLimiter.hpp)
    // CICSAM left [0, 1] at the knuckle and the run stopped at step 11,
    // whatever the time step; with it the whole drop runs in bounds.
    TwoPhaseRun run("wedgeEntry", {"schemes.convection.alpha=CICSAM", "time.endTime=0.006"});
    double lowest = 0, highest = 1;
    while (run.loop->step()) {
        lowest = std::min(lowest, run.solver->minAlpha());
        highest = std::max(highest, run.solver->maxAlpha());
    }
    std::printf("%ld steps, alpha [%.3g, 1%+.3g]\n", run.loop->steps(), lowest, highest - 1);
    EXPECT_GT(run.loop->steps(), 40);
    EXPECT_GE(lowest, -1e-6);
    EXPECT_LE(highest, 1 + 1e-6);
}

}  // namespace
}  // namespace numels::verification::wedgeEntry
