// The Krylov solvers on a distributed matrix, run by mpirun on 1, 2 and 4
// ranks: a Helmholtz equation (V x - sum |Sf|/|d| (x_N - x_P) = V f, with an
// upwinded convection term for bicgstab) on every rank's local mesh gives the
// serial solution of the whole mesh to the solver's tolerance, ghosts
// included (pcg with DIC and with AMG, amg, bicgstab); a solver that is not
// distributed says so.
#include "PartitionTestSupport.hpp"

#include "InputError.hpp"
#include "fvm/LduSystem.hpp"
#include "linear/CsrMatrix.hpp"
#include "linear/LinearSolver.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/LocalMesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace numels::parallel {
namespace {

fvm::LduSystem helmholtz(const mesh::PolyMesh& mesh, bool convection) {
    const auto& g = mesh.geometry();
    fvm::LduSystem eq;
    eq.resize(mesh.nCells(), mesh.nInternalFaces());
    for (Index c = 0; c < mesh.nCells(); ++c) {
        eq.diag[c] = g.V[c];
        eq.source[c] = g.V[c] * (1.0 + std::sin(3.0 * g.C[c].x()) + 4.0 * g.C[c].y() * g.C[c].z());
    }
    for (Index f = 0; f < mesh.nInternalFaces(); ++f) {
        const double a = g.magSf[f] / g.d[f].norm();
        eq.upper[f] = eq.lower[f] = -a;
        eq.diag[mesh.owner()[f]] += a;
        eq.diag[mesh.neighbour()[f]] += a;
        if (!convection) continue;
        // Upwind convection by the flux F = (2, 1, 0).Sf: non-symmetric.
        const double F = Vec3(2.0, 1.0, 0.0).dot(g.Sf[f]);
        eq.diag[mesh.owner()[f]] += std::max(F, 0.0);
        eq.upper[f] += std::min(F, 0.0);
        eq.diag[mesh.neighbour()[f]] -= std::min(F, 0.0);
        eq.lower[f] -= std::max(F, 0.0);
    }
    return eq;
}

std::vector<double> solve(const mesh::PolyMesh& mesh, const std::string& solverJson, bool convection = false) {
    const auto eq = helmholtz(mesh, convection);
    linear::CsrMatrix A(mesh);
    A.fill(eq);
    const Dict dict = Dict::parse(solverJson, "case.json");
    auto solver = registry::Registry<linear::LinearSolver>::instance().create({"x"}, dict);
    std::vector<double> x(static_cast<std::size_t>(mesh.nCells()), 0.0);
    const auto stats = solver->solve(A, eq.source, x);
    EXPECT_TRUE(stats.converged) << stats.iterations << " iterations, residual " << stats.finalResidual;
    return x;
}

TEST(DistributedPcg, GivesTheSerialSolutionOnEveryRank) {
    const auto& comm = world();
    const auto mesh = test::periodicBox();
    const auto serial = solve(*mesh, R"({"type": "pcg", "tolerance": 1e-14, "maxIter": 1000})");
    const auto local = localMesh(*mesh, test::decompose(*mesh, "\"metis\"", comm.size()), comm);
    const auto x = solve(*local, R"({"type": "pcg", "tolerance": 1e-12, "maxIter": 1000})");
    double scale = 0.0;
    for (double v : serial) scale = std::max(scale, std::abs(v));
    const auto& globalCell = local->partition()->globalCell;
    for (Index c = 0; c < local->nCells(); ++c)
        EXPECT_NEAR(x[c], serial[globalCell[c]], 1e-9 * scale) << "cell " << c << (c < local->nOwnedCells() ? "" : " (ghost)");
}

TEST(DistributedPcg, AmgGivesTheSerialSolution) {
    // pcg with the global BoomerAMG hierarchy, and amg's own V-cycles.
    const auto& comm = world();
    const auto mesh = test::periodicBox();
    const auto serial = solve(*mesh, R"({"type": "pcg", "tolerance": 1e-14, "maxIter": 1000})");
    const auto local = localMesh(*mesh, test::decompose(*mesh, "\"metis\"", comm.size()), comm);
    double scale = 0.0;
    for (double v : serial) scale = std::max(scale, std::abs(v));
    const auto& globalCell = local->partition()->globalCell;
    for (const char* settings : {R"({"type": "pcg", "preconditioner": "AMG", "tolerance": 1e-12, "maxIter": 1000})",
                                 R"({"type": "amg", "tolerance": 1e-12, "maxIter": 1000})"}) {
        SCOPED_TRACE(settings);
        const auto x = solve(*local, settings);
        for (Index c = 0; c < local->nCells(); ++c)
            EXPECT_NEAR(x[c], serial[globalCell[c]], 1e-9 * scale) << "cell " << c;
    }
}

TEST(DistributedBiCgStab, GivesTheSerialSolutionOnEveryRank) {
    const auto& comm = world();
    const auto mesh = test::periodicBox();
    const auto serial = solve(*mesh, R"({"type": "bicgstab", "tolerance": 1e-14, "maxIter": 1000})", true);
    const auto local = localMesh(*mesh, test::decompose(*mesh, "\"metis\"", comm.size()), comm);
    const auto x = solve(*local, R"({"type": "bicgstab", "tolerance": 1e-12, "maxIter": 1000})", true);
    double scale = 0.0;
    for (double v : serial) scale = std::max(scale, std::abs(v));
    const auto& globalCell = local->partition()->globalCell;
    for (Index c = 0; c < local->nCells(); ++c)
        EXPECT_NEAR(x[c], serial[globalCell[c]], 1e-9 * scale) << "cell " << c;
}

TEST(DistributedPcg, ASerialSolverOnADistributedMatrixSaysSo) {
    const auto& comm = world();
    if (!comm.parallel()) GTEST_SKIP() << "one rank: every matrix is whole";
    const auto mesh = test::periodicBox();
    const auto local = localMesh(*mesh, test::decompose(*mesh, "\"metis\"", comm.size()), comm);
    try {
        solve(*local, R"({"type": "cholmod"})");
        FAIL() << "no error";
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find("does not run distributed yet"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace numels::parallel
