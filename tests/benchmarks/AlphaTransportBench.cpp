// µs per cell per time step of alpha transport (cases/shearFlow, CICSAM,
// Crank-Nicolson, Co = 0.5; or cases/obliqueStep at Co = 0.36, dt = 5e-4 on
// 512^2) on 256^2 and 512^2, split into interpolation (gradient and scheme
// weights), update (divergence, implicit iterations, boundary update), flux
// (face fluxes of the prescribed velocity) and the rest (Courant number,
// bounds, history). Fields are not written.
//   build/tests/alphaTransportBench [steps] [scheme] [timeScheme] [shearFlow|obliqueStep]
#include "CaseRunner.hpp"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace numels;

int main(int argc, char** argv) {
    const int steps = argc > 1 ? std::stoi(argv[1]) : 40;
    const std::string scheme = argc > 2 ? argv[2] : "CICSAM";
    const std::string timeScheme = argc > 3 ? argv[3] : "CrankNicolson";
    const std::string caseName = argc > 4 ? argv[4] : "shearFlow";
    const bool oblique = caseName == "obliqueStep";
    std::printf("alpha transport, %s, %s, %s, %d steps at Co = %s (fixed deltaT)\n\n", caseName.c_str(), scheme.c_str(),
                timeScheme.c_str(), steps, oblique ? "0.36" : "0.5");
    std::printf("| grid | cells | us/cell/step | interpolation | update | flux | rest | iterations/step |\n"
                "|---|---|---|---|---|---|---|---|\n");
    for (int n : {256, 512}) {
        // shearFlow: Co = 0.5 at the largest speed (about 1 m/s), 0.5 h / 2;
        // obliqueStep: 5e-4 s on 512^2, the outflow Courant number 1.41 dt / h = 0.36.
        const double dt = oblique ? 0.256 / n : 0.25 / n;
        std::vector<std::string> sets{"mesh.blocks.0.cells=[" + std::to_string(n) + "," + std::to_string(n) + ",1]",
                                      "schemes.convection.alpha=" + scheme, "schemes.time=" + timeScheme,
                                      "time.adjustTimeStep=false", "time.deltaT=" + std::to_string(dt),
                                      "time.endTime=" + std::to_string(dt * steps * 1.0000001),
                                      "output.progressInterval=1000000"};
        if (!oblique) sets.push_back("initial.alpha.samples=1");
        verification::AlphaRun r(caseName, sets);
        long iterations = 0;
        const auto t0 = std::chrono::steady_clock::now();
        while (r.loop->step()) iterations += r.solver->lastIterations();
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const auto stage = [&](const char* s) { return verification::stageSeconds(*r.loop, s); };
        const double cells = static_cast<double>(r.mesh->nCells());
        const double perCellStep = 1e6 / (cells * static_cast<double>(r.loop->steps()));
        const double rest = wall - stage("interpolation") - stage("update") - stage("flux");
        std::printf("| %d^2 | %.0f | %.3f | %.3f | %.3f | %.3f | %.3f | %.2f |\n", n, cells, wall * perCellStep,
                    stage("interpolation") * perCellStep, stage("update") * perCellStep, stage("flux") * perCellStep,
                    rest * perCellStep, static_cast<double>(iterations) / static_cast<double>(r.loop->steps()));
        std::fflush(stdout);
    }
    return 0;
}
