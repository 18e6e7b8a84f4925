// How the cost of a whole two-phase step grows with the mesh: the 3-D dam
// break (cases/damBreak3D, 50 465 cells) refined by mesh.refinement (factor 2:
// 8x the cells, 2.7: about 1e6), the same case settings (Courant limits, two
// outer correctors), p_rgh by the solver given. After two steps of warming up
// (the first factorisation or AMG set-up, scratch sizing) it times STEPS
// steps: µs per cell per step, split by stage, and the exponent e of the cost
// of a step, T ~ N^e, between consecutive sizes (1 when the cost per cell
// stays flat; interFoam's is about 1.3 on its dam break, the pressure
// iterations growing with the mesh).
//   build/tests/scalingBench [STEPS] [P_RGH_SOLVER_JSON] [FACTOR]...
//   build/tests/scalingBench 3 '{"type": "pcg", "preconditioner": "DIC", "tolerance": 1e-7}' 1 2 2.7
#include "CaseRunner.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace numels;

namespace {

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

}  // namespace

int main(int argc, char** argv) {
    const int steps = argc > 1 ? std::stoi(argv[1]) : 3;
    const std::string solver = argc > 2 ? argv[2] : R"({"type": "pcg", "preconditioner": "DIC", "tolerance": 1e-7})";
    std::vector<double> factors;
    for (int i = 3; i < argc; ++i) factors.push_back(std::stod(argv[i]));
    if (factors.empty()) factors = {1, 2, 2.7};
    constexpr int warmUp = 2;
    const std::vector<std::string> stages{"momentum", "pressure", "alpha"};

    std::printf("damBreak3D, p_rgh %s, %d warm-up steps, %d timed\n\n", solver.c_str(), warmUp, steps);
    std::printf("| cells | s/step | us/cell/step | momentum | pressure | alpha | other | exponent |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    double lastCells = 0, lastStep = 0;
    for (const double factor : factors) {
        verification::TwoPhaseRun run("damBreak3D",
                                      {"mesh.refinement=" + verification::exactNumber(factor),
                                       "solvers.p_rgh=" + solver, "output.functions=[]"},
                                      std::filesystem::temp_directory_path() / "numels_scalingBench");
        for (int i = 0; i < warmUp; ++i) run.loop->step();
        std::vector<double> before;
        for (const auto& s : stages) before.push_back(verification::stageSeconds(*run.loop, s));
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < steps; ++i) run.loop->step();
        const double wall = seconds(t0, std::chrono::steady_clock::now());
        const double cells = static_cast<double>(run.mesh->nCells());
        const double perStep = wall / steps, scale = 1e6 / (cells * steps);
        std::printf("| %.0f | %.3f | %.2f |", cells, perStep, wall * scale);
        double staged = 0;
        for (std::size_t k = 0; k < stages.size(); ++k) {
            const double s = verification::stageSeconds(*run.loop, stages[k]) - before[k];
            staged += s;
            std::printf(" %.2f |", s * scale);
        }
        std::printf(" %.2f |", (wall - staged) * scale);
        if (lastCells > 0) std::printf(" %.2f |\n", std::log(perStep / lastStep) / std::log(cells / lastCells));
        else std::printf(" |\n");
        std::fflush(stdout);
        lastCells = cells;
        lastStep = perStep;
    }
    return 0;
}
