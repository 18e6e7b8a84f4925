// The dam break with an obstacle (cases/damBreakObstacle: OpenFOAM's damBreak
// tutorial geometry) on the tutorial's mesh of 2 268 cells and on its 2x and
// 4x refinements (every block's cells doubled, 9 072 and 36 288 cells), with
// p_rgh by cholmod and by pcg (DIC): µs per cell per time step split into
// the stages momentum, pressure, alpha, other (time step, checks) and output
// (fields every 0.05 s, the history rows, the case's function objects), the
// p_rgh iterations of the last solve of a step (nOuterCorrectors solves a
// step), the largest water-volume change and the surge front along the
// floor at fixed times. The run is the loop's own run(), as `numels run`
// does it, into a temporary folder.
//   build/tests/damBreakObstacleBench [END_TIME] [LARGEST_FACTOR]
#include "CaseRunner.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace numels;

namespace {

// The tutorial's five blocks: cells along x and y at factor 1.
constexpr std::array<std::array<int, 2>, 5> tutorialCells{{{23, 8}, {19, 8}, {23, 42}, {4, 42}, {19, 42}}};

std::vector<std::string> refinement(int factor) {
    std::vector<std::string> out;
    for (std::size_t b = 0; b < tutorialCells.size(); ++b)
        out.push_back("mesh.blocks." + std::to_string(b) + ".cells=[" + std::to_string(factor * tutorialCells[b][0]) +
                      "," + std::to_string(factor * tutorialCells[b][1]) + ",1]");
    return out;
}

// Linear interpolation of a history column at time t (NaN outside it).
double at(const std::vector<double>& time, const std::vector<double>& value, double t) {
    for (std::size_t i = 1; i < time.size(); ++i)
        if (time[i - 1] <= t && t <= time[i])
            return time[i] > time[i - 1] ? value[i - 1] + (value[i] - value[i - 1]) * (t - time[i - 1]) / (time[i] - time[i - 1])
                                         : value[i];
    return std::nan("");
}

}  // namespace

int main(int argc, char** argv) {
    const double endTime = argc > 1 ? std::stod(argv[1]) : 0.4;
    const int largest = argc > 2 ? std::stoi(argv[2]) : 4;
    const std::vector<double> frontTimes{0.05, 0.1, 0.2, 0.3, 0.4};
    std::printf("damBreakObstacle to t = %g s, CrankNicolson, CICSAM, 2 outer correctors, maxCourant 0.5, "
                "maxInterfaceCourant 0.25\n\n", endTime);
    std::printf("| cells | p_rgh | steps | us/cell/step | momentum | pressure | alpha | other | output | "
                "p_rgh iterations | volume change |");
    for (double t : frontTimes)
        if (t <= endTime + 1e-12) std::printf(" front %g s [m] |", t);
    std::printf("\n|---|---|---|---|---|---|---|---|---|---|---|");
    for (double t : frontTimes)
        if (t <= endTime + 1e-12) std::printf("---|");
    std::printf("\n");
    for (int factor = 1; factor <= largest; factor *= 2) {
        for (const std::string pSolver : {"cholmod", "pcg"}) {
            auto overrides = refinement(factor);
            overrides.push_back(pSolver == "pcg" ? R"(solvers.p_rgh={"type":"pcg","preconditioner":"DIC","tolerance":1e-8})"
                                                 : R"(solvers.p_rgh={"type":"cholmod"})");
            overrides.push_back("time.endTime=" + verification::exactNumber(endTime));
            verification::TwoPhaseRun r("damBreakObstacle", overrides);
            const auto t0 = std::chrono::steady_clock::now();
            r.loop->run();
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const auto stage = [&](const char* s) { return verification::stageSeconds(*r.loop, s); };
            const double perCellStep = 1e6 / (static_cast<double>(r.mesh->nCells()) * static_cast<double>(r.loop->steps()));
            const double other = stage("total") - stage("momentum") - stage("pressure") - stage("alpha") - stage("output");

            const auto history = verification::ReferenceTable::read(r.outputDir / "history" / "solver.csv");
            const auto iterations = history.column("p_rgh iterations");
            const auto change = history.column("water volume change");
            double meanIterations = 0, largestChange = 0;
            for (double i : iterations) meanIterations += i / static_cast<double>(iterations.size());
            for (double c : change) largestChange = std::max(largestChange, std::abs(c));
            const auto fronts = verification::ReferenceTable::read(r.outputDir / "history" / "floorFront.csv");

            std::printf("| %ld | %s | %ld | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.1f | %.1e |", static_cast<long>(r.mesh->nCells()),
                        pSolver.c_str(), r.loop->steps(), wall * perCellStep, stage("momentum") * perCellStep,
                        stage("pressure") * perCellStep, stage("alpha") * perCellStep, other * perCellStep,
                        stage("output") * perCellStep, meanIterations, largestChange);
            for (double t : frontTimes)
                if (t <= endTime + 1e-12) std::printf(" %.4f |", at(fronts.column("t [s]"), fronts.column("front [m]"), t));
            std::printf("\n");
            std::fflush(stdout);
        }
    }
    return 0;
}
