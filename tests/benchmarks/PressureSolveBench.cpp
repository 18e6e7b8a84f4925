// The pressure solve of a 3-D two-phase flow: p_rgh with 1/rho at the faces
// on a 1 m cube of n^3 cells with water below the plane z = 0.55 + 0.1 x and
// air above (density ratio 830), an atmosphere on top, walls elsewhere, and
// the divergence of a swirling face flux as the right-hand side
// (tests/unit/linear/TwoPhasePressure.hpp), solved from zero to a normalised
// residual of 1e-7 (cases/damBreak3D's p_rgh tolerance) by amg, pcg with the
// AMG preconditioner (numels' defaults, and hypre's default of no aggressive
// coarsening), pcg with DIC, and cholmod.
//
// For each solver, the solves of a run's steps:
//   first    the solver's first solve (hypre matrix or CHOLMOD analysis, set-up, solve)
//   new      new values in the same pattern (a two-phase step: set-up + solve)
//   same     the same values again (set-up reused: the solve alone)
// new and same are the fastest of three (the surface moved 1 mm up and back;
// one for cholmod above 200 000 cells),
// set-up = new - same; iterations and final residual the largest of the three. µs are per cell per solve; memory is the heap the
// solver holds after its first solve (glibc mallinfo2: hypre's and CHOLMOD's
// allocations included), in bytes per cell.
//   build/tests/pressureSolveBench [N,N,...] [CHOLMOD_MAX_CELLS] [SOLVERS]     default 37,74,100 and 500000
// SOLVERS, a JSON object {"label": {solver settings}, ...}, replaces the four,
// e.g. '{"PMIS": {"type": "amg", "coarsening": "PMIS", "tolerance": 1e-7}}'.
//
// The steps of a run with the AMG set-up reused ("setupReuse", BoomerAmg.hpp):
//   build/tests/pressureSolveBench steps [N,N,...] [STEPS]     default 37,74,100 and 16
// amg and pcg+AMG at setupReuse 1, 2, 4, 8 (setupReuseGrowth 1.5) solve STEPS
// matrices, the surface 1 mm higher each (a slow two-phase run: 0.04-0.1 of a
// cell a step), each from zero; per step the mean µs per cell (set-ups
// included) and the mean and largest iterations.
#include "CaseRunner.hpp"
#include "TwoPhasePressure.hpp"

#include "dictionary/Dict.hpp"
#include "linear/CsrMatrix.hpp"
#include "linear/LinearSolver.hpp"
#include "registry/Registry.hpp"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

using namespace numels;

namespace {

double seconds(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double heapBytes() {
    const struct mallinfo2 m = mallinfo2();
    return static_cast<double>(m.uordblks + m.hblkhd);
}

struct Timed {
    linear::SolveStats stats;
    double seconds;
};

Timed timedSolve(linear::LinearSolver& solver, const linear::CsrMatrix& A, std::span<const double> b) {
    std::vector<double> x(b.size(), 0.0);
    const auto t0 = std::chrono::steady_clock::now();
    const linear::SolveStats stats = solver.solve(A, b, x);
    return {stats, seconds(t0)};
}

std::vector<int> sizesOf(const char* text) {
    std::vector<int> sizes;
    std::stringstream list(text);
    for (std::string n; std::getline(list, n, ',');) sizes.push_back(std::stoi(n));
    return sizes;
}

void warmUp() {
    // MPI and hypre started before the first timing (an OpenMPI singleton: 0.1 s).
    const auto mesh = testing::box(4, 4, 4, 1.0, 1.0, 1.0);
    const fvm::LduSystem eq = testing::twoPhasePressure(*mesh, 0.25);
    linear::CsrMatrix A(*mesh);
    A.fill(eq);
    const Dict d = Dict::fromJson(nlohmann::json{{"type", "amg"}}, "bench", "solvers.p_rgh");
    timedSolve(*registry::Registry<linear::LinearSolver>::instance().create({"p_rgh"}, d), A, eq.source);
}

int runSteps(const std::vector<int>& sizes, int steps) {
    std::printf("two-phase p_rgh, %d steps, the surface 1 mm higher each, to 1e-7 from zero\n\n", steps);
    std::printf("| cells | solver | setupReuse | us/cell a step | iterations (mean) | iterations (max) |\n"
                "|---|---|---|---|---|---|\n");
    for (int n : sizes) {
        const auto mesh = testing::box(n, n, n, 1.0, 1.0, 1.0);
        auto step = [&](int k) {  // built again for each solver: 10^6 cells' equations do not all fit
            testing::TwoPhaseSettings s;
            s.level += 1e-3 * k;
            return testing::twoPhasePressure(*mesh, 1.0 / n, s);
        };
        const double cells = static_cast<double>(mesh->nCells());
        for (const char* type : {"amg", "pcg+AMG"}) {
            for (int reuse : {1, 2, 4, 8}) {
                nlohmann::json settings = {{"type", "amg"}, {"tolerance", 1e-7}, {"setupReuse", reuse}};
                if (std::string(type) == "pcg+AMG")
                    settings = {{"type", "pcg"}, {"preconditioner", "AMG"}, {"tolerance", 1e-7},
                                {"amg", {{"setupReuse", reuse}}}};
                linear::CsrMatrix A(*mesh);
                const fvm::LduSystem start = step(0);
                A.fill(start);
                const Dict d = Dict::fromJson(settings, "bench", "solvers.p_rgh");
                const auto solver = registry::Registry<linear::LinearSolver>::instance().create({"p_rgh"}, d);
                timedSolve(*solver, A, start.source);  // the hypre matrix and the first set-up
                double total = 0.0;
                int iterations = 0, most = 0;
                for (int k = 1; k <= steps; ++k) {
                    const fvm::LduSystem eq = step(k);
                    A.fill(eq);
                    const Timed t = timedSolve(*solver, A, eq.source);
                    total += t.seconds;
                    iterations += t.stats.iterations;
                    most = std::max(most, t.stats.iterations);
                    if (!t.stats.converged) std::printf("(step %d did not converge)\n", k);
                }
                std::printf("| %.0f | %s | %d | %.2f | %.1f | %d |\n", cells, type, reuse,
                            total / steps * 1e6 / cells, static_cast<double>(iterations) / steps, most);
                std::fflush(stdout);
            }
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc > 1 && std::string(argv[1]) == "steps") {
        verification::plugins();
        warmUp();
        return runSteps(argc > 2 ? sizesOf(argv[2]) : std::vector<int>{37, 74, 100}, argc > 3 ? std::stoi(argv[3]) : 16);
    }
    std::vector<int> sizes{37, 74, 100};
    if (argc > 1) sizes = sizesOf(argv[1]);
    const double cholmodMaxCells = argc > 2 ? std::stod(argv[2]) : 5e5;
    verification::plugins();  // the block mesh source and the linear solvers
    warmUp();

    std::vector<std::pair<std::string, nlohmann::json>> solvers{
        {"amg", {{"type", "amg"}, {"tolerance", 1e-7}}},
        {"pcg+AMG", {{"type", "pcg"}, {"preconditioner", "AMG"}, {"tolerance", 1e-7}}},
        {"pcg+AMG, no aggressive coarsening",
         {{"type", "pcg"}, {"preconditioner", "AMG"}, {"tolerance", 1e-7}, {"amg", {{"aggressiveLevels", 0}}}}},
        {"pcg+DIC", {{"type", "pcg"}, {"preconditioner", "DIC"}, {"tolerance", 1e-7}, {"maxIter", 5000}}},
        {"cholmod", {{"type", "cholmod"}}}};

    if (argc > 3) {
        solvers.clear();
        const nlohmann::json given = nlohmann::json::parse(argv[3]);
        for (const auto& [label, settings] : given.items()) solvers.emplace_back(label, settings);
    }
    std::printf("two-phase p_rgh, 1 m cube, water below z = 0.55 + 0.1 x (rho 1000 / 1.205), to 1e-7 from zero\n\n");
    std::printf("| cells | solver | iterations | first [us/cell] | new values: set-up + solve [us/cell] | set-up | "
                "solve | memory [bytes/cell] | final residual |\n|---|---|---|---|---|---|---|---|---|\n");
    for (int n : sizes) {
        const auto mesh = testing::box(n, n, n, 1.0, 1.0, 1.0);
        const fvm::LduSystem eq = testing::twoPhasePressure(*mesh, 1.0 / n);
        testing::TwoPhaseSettings moved;  // the next step: the surface 1 mm higher
        moved.level += 1e-3;
        const fvm::LduSystem next = testing::twoPhasePressure(*mesh, 1.0 / n, moved);
        const double cells = static_cast<double>(mesh->nCells());
        for (const auto& [name, settings] : solvers) {
            if (name == "cholmod" && cells > cholmodMaxCells) {
                std::printf("| %.0f | cholmod | skipped (over %.0f cells: the 3-D factor's fill-in) | | | | | | |\n",
                            cells, cholmodMaxCells);
                continue;
            }
            linear::CsrMatrix A(*mesh);
            A.fill(eq);
            const double heap0 = heapBytes();
            const Dict d = Dict::fromJson(settings, "bench", "solvers.p_rgh");
            const auto solver = registry::Registry<linear::LinearSolver>::instance().create({"p_rgh"}, d);
            const Timed first = timedSolve(*solver, A, eq.source);
            const double memory = heapBytes() - heap0;
            // Fastest of three, the machine being shared: new values (the
            // surface moved back and forth), then the same values again.
            double changedSeconds = 1e300, sameSeconds = 1e300;
            int iterations = 0;
            double finalResidual = 0.0;
            // One repeat for a large CHOLMOD factorisation (tens of seconds each).
            const int repeats = name == "cholmod" && cells > 2e5 ? 1 : 3;
            for (int r = 0; r < repeats; ++r) {
                const fvm::LduSystem& e = r % 2 == 0 ? next : eq;
                A.fill(e);
                const Timed changed = timedSolve(*solver, A, e.source);
                const Timed same = timedSolve(*solver, A, e.source);
                changedSeconds = std::min(changedSeconds, changed.seconds);
                sameSeconds = std::min(sameSeconds, same.seconds);
                iterations = std::max(iterations, changed.stats.iterations);
                finalResidual = std::max(finalResidual, changed.stats.finalResidual);
            }
            const double us = 1e6 / cells;
            std::printf("| %.0f | %s | %d | %.2f | %.2f | %.2f | %.2f | %.0f | %.1e |\n", cells, name.c_str(),
                        iterations, first.seconds * us, changedSeconds * us,
                        std::max(changedSeconds - sameSeconds, 0.0) * us, sameSeconds * us, memory / cells,
                        finalResidual);
            std::fflush(stdout);
        }
    }
    return 0;
}
