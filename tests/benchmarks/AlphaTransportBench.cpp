// µs per cell per time step of alpha transport (cases/shearFlow, CICSAM,
// Crank-Nicolson, Co = 0.5) on 256^2 and 512^2, split into interpolation
// (gradient and scheme weights), update (divergence, implicit iterations,
// boundary update) and flux (face fluxes of the prescribed velocity, Courant
// number). Fields are not written.
//   build/tests/alphaTransportBench [steps] [scheme] [timeScheme]
#include "CaseRunner.hpp"

#include <chrono>
#include <cstdio>
#include <string>

using namespace numels;

int main(int argc, char** argv) {
    const int steps = argc > 1 ? std::stoi(argv[1]) : 40;
    const std::string scheme = argc > 2 ? argv[2] : "CICSAM";
    const std::string timeScheme = argc > 3 ? argv[3] : "CrankNicolson";
    std::printf("alpha transport, shearFlow, %s, %s, %d steps at Co = 0.5 (fixed deltaT)\n\n", scheme.c_str(),
                timeScheme.c_str(), steps);
    std::printf("| grid | cells | us/cell/step | interpolation | update | flux | iterations/step |\n|---|---|---|---|---|---|---|\n");
    for (int n : {256, 512}) {
        // deltaT for Co = 0.5 at the largest speed (about 1 m/s): 0.5 h / 2.
        const double dt = 0.25 / n;
        verification::AlphaRun r("shearFlow",
                                 {"mesh.blocks.0.cells=[" + std::to_string(n) + "," + std::to_string(n) + ",1]",
                                  "schemes.convection.alpha=" + scheme, "schemes.time=" + timeScheme,
                                  "time.adjustTimeStep=false", "time.deltaT=" + std::to_string(dt),
                                  "time.endTime=" + std::to_string(dt * steps * 1.0000001),
                                  "initial.alpha.samples=1"});
        long iterations = 0;
        const auto t0 = std::chrono::steady_clock::now();
        while (r.loop->step()) iterations += r.solver->lastIterations();
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const auto stage = [&](const char* s) { return verification::stageSeconds(*r.loop, s); };
        const double cells = static_cast<double>(r.mesh->nCells());
        const double perCellStep = 1e6 / (cells * static_cast<double>(r.loop->steps()));
        std::printf("| %d^2 | %.0f | %.3f | %.3f | %.3f | %.3f | %.1f |\n", n, cells, wall * perCellStep,
                    stage("interpolation") * perCellStep, stage("update") * perCellStep, stage("flux") * perCellStep,
                    static_cast<double>(iterations) / static_cast<double>(r.loop->steps()));
        std::fflush(stdout);
    }
    return 0;
}
