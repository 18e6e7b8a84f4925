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
//
// THREADS is a comma-separated list of thread counts (default 1); with more
// than one, each mesh and solver is run on each count in turn, REPEATS times
// (alternating, so that a busy machine slows them alike), each row shows the
// fastest of the repeats, and a last table gives the speed-up of the whole
// step and of each stage against the first count.
//   build/tests/damBreakObstacleBench [END_TIME] [LARGEST_FACTOR] [THREADS] [REPEATS]
//   build/tests/damBreakObstacleBench 0.4 4 1,2 3
#include "CaseRunner.hpp"
#include "ThreadSweep.hpp"

#include "parallel/Threads.hpp"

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
    const std::vector<int> threadCounts = benchmarks::threadList(argc > 3 ? argv[3] : "1");
    const int repeats = argc > 4 ? std::stoi(argv[4]) : 1;
    const std::vector<double> frontTimes{0.05, 0.1, 0.2, 0.3, 0.4};
    std::printf("damBreakObstacle to t = %g s, CrankNicolson, CICSAM, 2 outer correctors, maxCourant 0.5, "
                "maxInterfaceCourant 0.25; fastest of %d run(s) per row\n\n", endTime, repeats);
    std::printf("| cells | p_rgh | threads | steps | us/cell/step | momentum | pressure | alpha | other | output | "
                "p_rgh iterations | volume change |");
    for (double t : frontTimes)
        if (t <= endTime + 1e-12) std::printf(" front %g s [m] |", t);
    std::printf("\n|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (double t : frontTimes)
        if (t <= endTime + 1e-12) std::printf("---|");
    std::printf("\n");
    const std::vector<std::string> stages{"total", "momentum", "pressure", "alpha", "other", "output"};
    benchmarks::SpeedUps speedUps(stages, threadCounts);
    for (int factor = 1; factor <= largest; factor *= 2) {
        for (const std::string pSolver : {"cholmod", "pcg"}) {
            auto overrides = refinement(factor);
            overrides.push_back(pSolver == "pcg" ? R"(solvers.p_rgh={"type":"pcg","preconditioner":"DIC","tolerance":1e-8})"
                                                 : R"(solvers.p_rgh={"type":"cholmod"})");
            overrides.push_back("time.endTime=" + verification::exactNumber(endTime));
            std::vector<benchmarks::StageTimes> best(threadCounts.size());
            for (int rep = 0; rep < repeats; ++rep) {
                for (std::size_t i = 0; i < threadCounts.size(); ++i) {
                    parallel::setThreadCount(threadCounts[i]);
                    verification::TwoPhaseRun r("damBreakObstacle", overrides);
                    const auto t0 = std::chrono::steady_clock::now();
                    r.loop->run();
                    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                    const auto stage = [&](const char* s) { return verification::stageSeconds(*r.loop, s); };
                    const double perCellStep =
                        1e6 / (static_cast<double>(r.mesh->nCells()) * static_cast<double>(r.loop->steps()));
                    const double other = stage("total") - stage("momentum") - stage("pressure") - stage("alpha") -
                                         stage("output");
                    benchmarks::StageTimes t;
                    t.perCellStep = {wall * perCellStep, stage("momentum") * perCellStep, stage("pressure") * perCellStep,
                                     stage("alpha") * perCellStep, other * perCellStep, stage("output") * perCellStep};
                    t.cells = r.mesh->nCells();
                    t.steps = r.loop->steps();

                    const auto history = verification::ReferenceTable::read(r.outputDir / "history" / "solver.csv");
                    const auto iterations = history.column("p_rgh iterations");
                    const auto change = history.column("water volume change");
                    for (double it : iterations) t.iterations += it / static_cast<double>(iterations.size());
                    for (double c : change) t.volumeChange = std::max(t.volumeChange, std::abs(c));
                    const auto fronts = verification::ReferenceTable::read(r.outputDir / "history" / "floorFront.csv");
                    for (double ft : frontTimes)
                        if (ft <= endTime + 1e-12)
                            t.extra.push_back(at(fronts.column("t [s]"), fronts.column("front [m]"), ft));
                    best[i].keepFastest(t);
                }
            }
            for (std::size_t i = 0; i < threadCounts.size(); ++i) {
                const auto& t = best[i];
                const auto& v = t.perCellStep;
                std::printf("| %ld | %s | %d | %ld | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.1f | %.1e |",
                            static_cast<long>(t.cells), pSolver.c_str(), threadCounts[i], t.steps, v[0], v[1], v[2],
                            v[3], v[4], v[5], t.iterations, t.volumeChange);
                for (double x : t.extra) std::printf(" %.4f |", x);
                std::printf("\n");
            }
            speedUps.add(std::to_string(best[0].cells) + " cells, " + pSolver, best);
            std::fflush(stdout);
        }
    }
    parallel::setThreadCount(1);
    speedUps.print();
    return 0;
}
