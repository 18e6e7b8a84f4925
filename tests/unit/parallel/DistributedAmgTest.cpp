// hypre's BoomerAMG on a distributed matrix, run by mpirun on 1, 2 and 4
// ranks: amg and pcg+AMG on the two-phase pressure equation (density ratio
// 830 at the faces, tests/unit/linear/TwoPhasePressure.hpp) of every rank's
// local mesh give cholmod's solution of the whole mesh to 1e-7 (a normalised
// residual of 1e-10 is about 1e-8 in the solution), ghosts included, in
// nearly the iterations of the serial solve: one global hierarchy, not block
// Jacobi. hypre's rows are numbered rank by rank; a reused hierarchy
// (setupReuse) gives the solution of the new matrix to the same tolerance.
#include "PartitionTestSupport.hpp"
#include "TwoPhasePressure.hpp"

#include "linear/Amg.hpp"
#include "linear/AmgPreconditioner.hpp"
#include "linear/CsrMatrix.hpp"
#include "linear/LinearSolver.hpp"
#include "linear/Pcg.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/LocalMesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace numels::parallel {
namespace {

const nlohmann::json amg = {{"type", "amg"}, {"tolerance", 1e-10}};
const nlohmann::json pcgAmg = {{"type", "pcg"}, {"preconditioner", "AMG"}, {"tolerance", 1e-10}};

std::unique_ptr<linear::LinearSolver> makeSolver(const nlohmann::json& settings) {
    return registry::Registry<linear::LinearSolver>::instance().create(
        {"p_rgh"}, Dict::fromJson(settings, "case.json", "solvers.p_rgh"));
}

const linear::BoomerAmg& hierarchyOf(const linear::LinearSolver& solver) {
    if (const auto* a = dynamic_cast<const linear::Amg*>(&solver)) return a->boomerAmg();
    const auto& pcg = dynamic_cast<const linear::Pcg&>(solver);
    return dynamic_cast<const linear::AmgPreconditioner&>(pcg.preconditioner()).boomerAmg();
}

// A 1 m cube of n^3 cells, water below z = level + 0.1 x, whole on every
// rank and cut into the ranks' local meshes.
struct Cube {
    int n;
    std::unique_ptr<mesh::PolyMesh> whole;
    std::unique_ptr<mesh::PolyMesh> local;

    explicit Cube(int cells) : n(cells), whole(testing::box(n, n, n, 1.0, 1.0, 1.0)) {
        local = localMesh(*whole, test::decompose(*whole, "\"metis\"", world().size()), world());
    }
    fvm::LduSystem equation(const mesh::PolyMesh& mesh, const testing::TwoPhaseSettings& s = {}) const {
        return testing::twoPhasePressure(mesh, 1.0 / n, s);
    }
    /// cholmod's solution of the whole mesh.
    std::vector<double> reference(const testing::TwoPhaseSettings& s = {}) const {
        const auto eq = equation(*whole, s);
        linear::CsrMatrix A(*whole);
        A.fill(eq);
        std::vector<double> x(eq.source.size(), 0.0);
        makeSolver({{"type", "cholmod"}})->solve(A, eq.source, x);
        return x;
    }
    /// max over the local cells (ghosts included) and the ranks of |x - reference| / max |reference|.
    double error(std::span<const double> x, std::span<const double> reference) const {
        double diff = 0.0, scale = 0.0;
        for (double v : reference) scale = std::max(scale, std::abs(v));
        const auto& globalCell = local->partition()->globalCell;
        for (Index c = 0; c < local->nCells(); ++c) diff = std::max(diff, std::abs(x[c] - reference[globalCell[c]]));
        return world().max(diff) / scale;
    }
};

linear::SolveStats solveOn(const mesh::PolyMesh& mesh, const fvm::LduSystem& eq, linear::LinearSolver& solver,
                           std::vector<double>& x) {
    linear::CsrMatrix A(mesh);
    A.fill(eq);
    x.assign(eq.source.size(), 0.0);
    return solver.solve(A, eq.source, x);
}

TEST(DistributedAmg, TwoPhasePressureGivesTheSerialSolutionInNearlyTheSerialIterations) {
    const Cube cube(16);
    const auto reference = cube.reference();
    for (const auto& settings : {amg, pcgAmg}) {
        SCOPED_TRACE(settings.dump() + " on " + std::to_string(world().size()) + " ranks");
        std::vector<double> x;
        const auto serialSolver = makeSolver(settings);
        EXPECT_TRUE(serialSolver->distributed());
        const auto serial = solveOn(*cube.whole, cube.equation(*cube.whole), *serialSolver, x);
        const auto solver = makeSolver(settings);
        const auto stats = solveOn(*cube.local, cube.equation(*cube.local), *solver, x);
        EXPECT_TRUE(stats.converged) << stats.iterations << " iterations, residual " << stats.finalResidual;
        EXPECT_LT(stats.finalResidual, 1e-10);
        EXPECT_LT(cube.error(x, reference), 1e-7);
        // Measured (serial -> 2, 4 ranks, metis): amg 42 -> 50, 56 V-cycles
        // (hypre's coarsening differs at the rank boundaries); pcg+AMG 17 -> 18, 19.
        const double allowed = settings["type"] == "amg" ? 1.4 * serial.iterations : serial.iterations + 3;
        EXPECT_LE(stats.iterations, allowed) << "serial " << serial.iterations;
        RecordProperty("iterations_" + settings["type"].get<std::string>(),
                       std::to_string(serial.iterations) + " -> " + std::to_string(stats.iterations));
    }
}

TEST(DistributedAmg, HypreRowsAreNumberedRankByRank) {
    const Cube cube(8);
    const auto solver = makeSolver(amg);
    std::vector<double> x;
    solveOn(*cube.local, cube.equation(*cube.local), *solver, x);
    const std::int64_t owned = cube.local->nOwnedCells();
    EXPECT_EQ(world().sum(owned), cube.whole->nCells());
    // Rank r's first row is the number of rows of the ranks before it.
    std::vector<std::int64_t> all(static_cast<std::size_t>(world().size()), 0);
    all[world().rank()] = owned;
    world().sum(std::span<std::int64_t>(all));
    std::int64_t mine = 0;
    for (int r = 0; r < world().rank(); ++r) mine += all[r];
    EXPECT_EQ(hierarchyOf(*solver).firstRow(), mine);
}

TEST(DistributedAmg, AReusedHierarchyGivesTheNewMatrixsSolution) {
    // New values, the surface where it was: water 1000 -> 1025 kg/m3.
    const Cube cube(16);
    testing::TwoPhaseSettings sea;
    sea.rhoWater = 1025.0;
    const auto reference = cube.reference(sea);
    for (nlohmann::json settings : {amg, pcgAmg}) {
        SCOPED_TRACE(settings.dump() + " on " + std::to_string(world().size()) + " ranks");
        if (settings["type"] == "amg")
            settings["setupReuse"] = 3;
        else
            settings["amg"] = {{"setupReuse", 3}};
        const auto solver = makeSolver(settings);
        linear::CsrMatrix A(*cube.local);
        A.fill(cube.equation(*cube.local));
        std::vector<double> x(static_cast<std::size_t>(cube.local->nCells()), 0.0);
        const auto first = solver->solve(A, cube.equation(*cube.local).source, x);
        const auto next = cube.equation(*cube.local, sea);
        A.fill(next);
        std::fill(x.begin(), x.end(), 0.0);
        const auto stats = solver->solve(A, next.source, x);
        const linear::BoomerAmg& h = hierarchyOf(*solver);
        EXPECT_EQ(h.setups(), 1);
        EXPECT_EQ(h.reuses(), 1);
        EXPECT_TRUE(stats.converged);
        EXPECT_LT(stats.finalResidual, 1e-10);
        EXPECT_LT(cube.error(x, reference), 1e-7);
        EXPECT_LE(stats.iterations, 1.5 * first.iterations);
        RecordProperty("iterations_" + settings["type"].get<std::string>(),
                       std::to_string(first.iterations) + " -> " + std::to_string(stats.iterations));
    }
}

}  // namespace
}  // namespace numels::parallel
