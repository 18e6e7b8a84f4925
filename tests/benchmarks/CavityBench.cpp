// µs per cell per time step of the incompressible solver on cases/cavity
// (Re = 100, Crank-Nicolson, Gamma, 2 outer correctors) at 128^2 and 256^2,
// split into momentum, pressure (projection), correction (continuity check,
// change of U) and output (U and p written every 5 steps, the history row and
// progress line of every step, the case's two lineSamples at write times),
// for the pressure solvers cholmod and pcg (DIC). The run is the solver's own
// run(), as `numels run` does it, into a temporary folder.
// THREADS (comma-separated, default 1) and REPEATS as in damBreakObstacleBench:
// each grid and solver on each thread count in turn, the fastest of the
// repeats per row, then the speed-ups.
//   build/tests/cavityBench [steps] [THREADS] [REPEATS]
//   build/tests/cavityBench 20 1,2 3
#include "CaseRunner.hpp"
#include "ThreadSweep.hpp"

#include "parallel/Threads.hpp"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace numels;

int main(int argc, char** argv) {
    const int steps = argc > 1 ? std::stoi(argv[1]) : 20;
    const std::vector<int> threadCounts = benchmarks::threadList(argc > 2 ? argv[2] : "1");
    const int repeats = argc > 3 ? std::stoi(argv[3]) : 1;
    std::printf("cavity, Re = 100, CrankNicolson, Gamma, %d steps at Co = 0.5 (fixed deltaT), 2 outer correctors; "
                "fastest of %d run(s) per row\n\n", steps, repeats);
    std::printf("| grid | p solver | threads | us/cell/step | momentum | pressure | other | output |\n"
                "|---|---|---|---|---|---|---|---|\n");
    benchmarks::SpeedUps speedUps({"total", "momentum", "pressure", "other", "output"}, threadCounts);
    for (int n : {128, 256}) {
        for (const std::string pSolver : {"cholmod", "pcg"}) {
            const double dt = 0.5 / n;
            const std::string p = pSolver == "pcg"
                                      ? R"(solvers.p={"type":"pcg","preconditioner":"DIC","tolerance":1e-8})"
                                      : R"(solvers.p={"type":"cholmod"})";
            std::vector<benchmarks::StageTimes> best(threadCounts.size());
            for (int rep = 0; rep < repeats; ++rep) {
                for (std::size_t i = 0; i < threadCounts.size(); ++i) {
                    parallel::setThreadCount(threadCounts[i]);
                    verification::FlowRun r(
                        "cavity", {"mesh.blocks.0.cells=[" + std::to_string(n) + "," + std::to_string(n) + ",1]", p,
                                   "time.adjustTimeStep=false", "time.deltaT=" + verification::exactNumber(dt),
                                   "time.endTime=" + verification::exactNumber(dt * steps),
                                   "time.writeInterval=" + verification::exactNumber(5 * dt),
                                   "solvers.steadyTolerance=0"});
                    const auto t0 = std::chrono::steady_clock::now();
                    r.loop->run();
                    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                    const auto stage = [&](const char* s) { return verification::stageSeconds(*r.loop, s); };
                    const double perCellStep =
                        1e6 / (static_cast<double>(r.mesh->nCells()) * static_cast<double>(r.loop->steps()));
                    const double rest = stage("total") - stage("momentum") - stage("pressure") - stage("output");
                    benchmarks::StageTimes t;
                    t.perCellStep = {wall * perCellStep, stage("momentum") * perCellStep,
                                     stage("pressure") * perCellStep, rest * perCellStep, stage("output") * perCellStep};
                    t.cells = r.mesh->nCells();
                    t.steps = r.loop->steps();
                    best[i].keepFastest(t);
                }
            }
            for (std::size_t i = 0; i < threadCounts.size(); ++i) {
                const auto& v = best[i].perCellStep;
                std::printf("| %d^2 | %s | %d | %.2f | %.2f | %.2f | %.2f | %.2f |\n", n, pSolver.c_str(),
                            threadCounts[i], v[0], v[1], v[2], v[3], v[4]);
            }
            speedUps.add(std::to_string(n) + "^2, " + pSolver, best);
            std::fflush(stdout);
        }
    }
    parallel::setThreadCount(1);
    speedUps.print();
    return 0;
}
