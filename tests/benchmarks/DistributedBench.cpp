// The speed-up of a distributed run: the 3-D dam break (cases/damBreak3D,
// refined by mesh.refinement) stepped on the ranks mpirun starts, p_rgh by
// the solver given. After WARMUP steps (default 20: the column's first steps
// barely need a pressure solve) it times STEPS steps and prints,
// on rank 0, µs per cell per step (cells of the whole mesh, so the figure
// falls as ranks are added) split by stage, each stage the slowest rank's.
// Run it on 1 and on 2 ranks and divide:
//   build/tests/distributedBench [STEPS] [P_RGH_SOLVER_JSON] [FACTOR] [WARMUP]
//   mpirun -np 1 build/tests/distributedBench 5 '{"type": "pcg", "preconditioner": "AMG", "tolerance": 1e-7}' 1
//   mpirun -np 2 build/tests/distributedBench 5 '{"type": "pcg", "preconditioner": "AMG", "tolerance": 1e-7}' 1
#include "CaseRunner.hpp"

#include "parallel/Communicator.hpp"
#include "parallel/GlobalCells.hpp"
#include "parallel/RunMeshes.hpp"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace numels;

int main(int argc, char** argv) {
    const int steps = argc > 1 ? std::stoi(argv[1]) : 5;
    const std::string solver = argc > 2 ? argv[2] : R"({"type": "pcg", "preconditioner": "AMG", "tolerance": 1e-7})";
    const double factor = argc > 3 ? std::stod(argv[3]) : 1.0;
    const int warmUp = argc > 4 ? std::stoi(argv[4]) : 20;
    verification::plugins();  // the mpi communicator among them
    const auto& comm = parallel::world();
    const algorithm::Case theCase(verification::casesDir() / "damBreak3D",
                                  {"mesh.refinement=" + verification::exactNumber(factor), "solvers.p_rgh=" + solver,
                                   "output.functions=[]"},
                                  verification::plugins());
    const auto meshes = parallel::distributeMesh(theCase.buildMesh(), theCase.dict(), comm);
    io::Log log;
    log.setQuiet(true);
    algorithm::TimeLoop loop(theCase, meshes.solved(), std::filesystem::temp_directory_path() / "numels_distributedBench",
                             log, false, std::nullopt, meshes.written());
    for (int i = 0; i < warmUp; ++i) loop.step();
    const std::vector<std::string> stages{"momentum", "pressure", "alpha"};
    std::vector<double> before;
    for (const auto& s : stages) before.push_back(verification::stageSeconds(loop, s));
    long iterations = 0;
    comm.barrier();
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < steps; ++i) {
        loop.step();
        iterations += loop.mode().historyRow()[2];  // p_rgh iterations
    }
    comm.barrier();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<double> staged;
    for (std::size_t k = 0; k < stages.size(); ++k)
        staged.push_back(comm.max(verification::stageSeconds(loop, stages[k]) - before[k]));
    const double cells = static_cast<double>(parallel::nGlobalCells(meshes.solved()));
    if (!comm.master()) return 0;
    const double scale = 1e6 / (cells * steps);
    std::printf("damBreak3D x%g, p_rgh %s, %d warm-up steps, %d timed\n\n", factor, solver.c_str(), warmUp, steps);
    std::printf("| ranks | cells | s/step | us/cell/step | momentum | pressure | alpha | other | p_rgh it (last) |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    double sum = 0;
    for (double s : staged) sum += s;
    std::printf("| %d | %.0f | %.3f | %.2f | %.2f | %.2f | %.2f | %.2f | %.1f |\n", comm.size(), cells, wall / steps,
                wall * scale, staged[0] * scale, staged[1] * scale, staged[2] * scale, (wall - sum) * scale,
                double(iterations) / steps);
    return 0;
}
