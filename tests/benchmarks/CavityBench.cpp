// µs per cell per time step of the incompressible solver on cases/cavity
// (Re = 100, Crank-Nicolson, Gamma, 2 outer correctors) at 128^2 and 256^2,
// split into momentum, pressure (projection), correction (continuity check,
// change of U) and output (U and p written every 5 steps, the history row and
// progress line of every step, the case's two lineSamples at write times),
// for the pressure solvers cholmod and pcg (DIC). The run is the solver's own
// run(), as `numels run` does it, into a temporary folder.
//   build/tests/cavityBench [steps]
#include "CaseRunner.hpp"

#include <chrono>
#include <cstdio>
#include <string>

using namespace numels;

int main(int argc, char** argv) {
    const int steps = argc > 1 ? std::stoi(argv[1]) : 20;
    std::printf("cavity, Re = 100, CrankNicolson, Gamma, %d steps at Co = 0.5 (fixed deltaT), 2 outer correctors\n\n",
                steps);
    std::printf("| grid | p solver | us/cell/step | momentum | pressure | other | output |\n"
                "|---|---|---|---|---|---|---|\n");
    for (int n : {128, 256}) {
        for (const std::string pSolver : {"cholmod", "pcg"}) {
            const double dt = 0.5 / n;
            const std::string p = pSolver == "pcg"
                                      ? R"(solvers.p={"type":"pcg","preconditioner":"DIC","tolerance":1e-8})"
                                      : R"(solvers.p={"type":"cholmod"})";
            verification::FlowRun r("cavity", {"mesh.blocks.0.cells=[" + std::to_string(n) + "," + std::to_string(n) + ",1]",
                                               p, "time.adjustTimeStep=false", "time.deltaT=" + verification::exactNumber(dt),
                                               "time.endTime=" + verification::exactNumber(dt * steps),
                                               "time.writeInterval=" + verification::exactNumber(5 * dt),
                                               "solvers.steadyTolerance=0"});
            const auto t0 = std::chrono::steady_clock::now();
            r.loop->run();
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const auto stage = [&](const char* s) { return verification::stageSeconds(*r.loop, s); };
            const double perCellStep = 1e6 / (static_cast<double>(r.mesh->nCells()) * static_cast<double>(r.loop->steps()));
            const double rest = stage("total") - stage("momentum") - stage("pressure") - stage("output");
            std::printf("| %d^2 | %s | %.2f | %.2f | %.2f | %.2f | %.2f |\n", n, pSolver.c_str(), wall * perCellStep,
                        stage("momentum") * perCellStep, stage("pressure") * perCellStep, rest * perCellStep,
                        stage("output") * perCellStep);
            std::fflush(stdout);
        }
    }
    return 0;
}
