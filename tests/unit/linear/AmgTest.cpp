// amg (BoomerAMG V-cycles) and pcg with the AMG preconditioner on 3-D
// equations of block meshes: a Poisson equation and the two-phase pressure
// equation at a density ratio of 830 (TwoPhasePressure.hpp), against
// cholmod; iteration counts under refinement; the set-up kept or redone; bad
// settings and bad matrices.
#include "LinearTestSupport.hpp"
#include "TwoPhasePressure.hpp"

#include "InputError.hpp"
#include "linear/Amg.hpp"
#include "linear/AmgPreconditioner.hpp"
#include "linear/Pcg.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

namespace numels {
namespace {

using ::testing::HasSubstr;

const nlohmann::json amgSolver = {{"type", "amg"}, {"tolerance", 1e-10}};
const nlohmann::json pcgAmg = {{"type", "pcg"}, {"preconditioner", "AMG"}, {"tolerance", 1e-10}};

const linear::BoomerAmg& hierarchyOf(const linear::LinearSolver& solver) {
    if (const auto* amg = dynamic_cast<const linear::Amg*>(&solver)) return amg->boomerAmg();
    const auto& pcg = dynamic_cast<const linear::Pcg&>(solver);
    return dynamic_cast<const linear::AmgPreconditioner&>(pcg.preconditioner()).boomerAmg();
}

struct Problem {
    std::unique_ptr<mesh::PolyMesh> mesh;
    fvm::LduSystem eq;
    linear::CsrMatrix A;
    std::vector<double> reference;  ///< cholmod's solution

    Problem(std::unique_ptr<mesh::PolyMesh> m, fvm::LduSystem e) : mesh(std::move(m)), eq(std::move(e)), A(*mesh) {
        A.fill(eq);
        reference = zeros();
        testing::makeSolver("cholmod")->solve(A, eq.source, reference);
    }
    std::vector<double> zeros() const { return std::vector<double>(static_cast<std::size_t>(mesh->nCells()), 0.0); }
    linear::SolveStats solve(const nlohmann::json& settings, std::vector<double>& x) const {
        x = zeros();
        return testing::makeSolver(settings, "p_rgh")->solve(A, eq.source, x);
    }
};

// A unit cube of n^3 cells, x = 1 + x_wall on every wall.
Problem poisson3D(int n) {
    auto mesh = testing::box(n, n, n, 1.0, 1.0, 1.0);
    fvm::LduSystem eq = testing::poisson(*mesh);
    return {std::move(mesh), std::move(eq)};
}

// A 1 x 1 x 1 m box of n^3 cells, water below z = 0.55 + 0.1 x.
Problem twoPhase(int n, const testing::TwoPhaseSettings& s = {}) {
    auto mesh = testing::box(n, n, n, 1.0, 1.0, 1.0);
    fvm::LduSystem eq = testing::twoPhasePressure(*mesh, 1.0 / n, s);
    return {std::move(mesh), std::move(eq)};
}

TEST(Amg, ReachesTheToleranceOnA3DPoissonEquationWithCholmodsSolution) {
    const Problem p = poisson3D(16);
    for (const auto& settings : {amgSolver, pcgAmg}) {
        SCOPED_TRACE(settings.dump());
        std::vector<double> x;
        const linear::SolveStats stats = p.solve(settings, x);
        EXPECT_TRUE(stats.converged);
        EXPECT_LT(stats.finalResidual, 1e-10);
        EXPECT_GT(stats.initialResidual, 0.1);
        EXPECT_LT(testing::relativeError(x, p.reference), 1e-8);
        EXPECT_LE(stats.iterations, settings["type"] == "amg" ? 40 : 18);  // measured: 29 amg, 13 pcg+AMG
        RecordProperty("iterations_" + settings["type"].get<std::string>(), stats.iterations);
    }
}

TEST(Amg, TwoPhasePressureAtDensityRatio830ReachesTheTolerance) {
    // Face coefficients 1/rho_f from 1/1000 to 1/1.205, jumping at the surface.
    const Problem p = twoPhase(24);
    for (const auto& settings : {amgSolver, pcgAmg}) {
        SCOPED_TRACE(settings.dump());
        std::vector<double> x;
        const linear::SolveStats stats = p.solve(settings, x);
        EXPECT_TRUE(stats.converged);
        EXPECT_LT(stats.finalResidual, 1e-10);
        // 1e-10 in OpenFOAM's normalised residual is about 1e-8 in the solution here.
        EXPECT_LT(testing::relativeError(x, p.reference), 1e-7);
        EXPECT_LE(stats.iterations, settings["type"] == "amg" ? 65 : 25);  // measured: 48 amg, 18 pcg+AMG
        RecordProperty("iterations_" + settings["type"].get<std::string>(), stats.iterations);
    }
}

TEST(Amg, IterationsNearlyIndependentOfTheMeshWhereDicsGrow) {
    // Two-phase pressure on 16^3 and 32^3 cells, to 1e-8. Measured: amg 33 ->
    // 39 cycles, pcg+AMG 14 -> 15, pcg+DIC 44 -> 87 iterations.
    const Problem coarse = twoPhase(16);
    const Problem fine = twoPhase(32);
    auto iterations = [&](const nlohmann::json& settings) {
        std::vector<double> x;
        const linear::SolveStats c = coarse.solve(settings, x);
        const linear::SolveStats f = fine.solve(settings, x);
        EXPECT_TRUE(c.converged && f.converged);
        return std::pair<int, int>{c.iterations, f.iterations};
    };
    const auto [amgCoarse, amgFine] = iterations({{"type", "amg"}, {"tolerance", 1e-8}});
    const auto [pcgAmgCoarse, pcgAmgFine] = iterations({{"type", "pcg"}, {"preconditioner", "AMG"}, {"tolerance", 1e-8}});
    const auto [dicCoarse, dicFine] = iterations({{"type", "pcg"}, {"preconditioner", "DIC"}, {"tolerance", 1e-8}});
    RecordProperty("amg", std::to_string(amgCoarse) + " -> " + std::to_string(amgFine));
    RecordProperty("pcgAMG", std::to_string(pcgAmgCoarse) + " -> " + std::to_string(pcgAmgFine));
    RecordProperty("pcgDIC", std::to_string(dicCoarse) + " -> " + std::to_string(dicFine));
    EXPECT_LE(pcgAmgFine, 1.5 * pcgAmgCoarse);
    EXPECT_LE(amgFine, 1.5 * amgCoarse);
    EXPECT_GE(dicFine, 1.6 * dicCoarse);  // DIC: about twice the iterations per halving of h
    EXPECT_LT(pcgAmgFine, dicFine / 4);
}

TEST(Amg, SetupReusedWhileTheValuesStayAndRedoneWhenTheyChange) {
    Problem p = twoPhase(8);
    for (const auto& settings : {amgSolver, pcgAmg}) {
        SCOPED_TRACE(settings.dump());
        linear::CsrMatrix A(*p.mesh);
        A.fill(p.eq);
        const auto solver = testing::makeSolver(settings, "p_rgh");
        const linear::BoomerAmg& amg = hierarchyOf(*solver);
        std::vector<double> x = p.zeros();
        solver->solve(A, p.eq.source, x);
        EXPECT_EQ(amg.setups(), 1);
        x = p.zeros();
        solver->solve(A, p.eq.source, x);  // same matrix: no new set-up
        A.fill(p.eq);                      // a refill that changes nothing keeps the values id
        x = p.zeros();
        solver->solve(A, p.eq.source, x);
        EXPECT_EQ(amg.setups(), 1);
        EXPECT_EQ(amg.matrixBuilds(), 1);

        fvm::LduSystem changed = p.eq;  // a new density field: new values, same pattern
        for (double& d : changed.diag) d *= 1.5;
        A.fill(changed);
        x = p.zeros();
        const linear::SolveStats stats = solver->solve(A, changed.source, x);
        EXPECT_EQ(amg.setups(), 2);
        EXPECT_EQ(amg.matrixBuilds(), 1);  // the hypre matrix refilled in place
        EXPECT_TRUE(stats.converged);
        EXPECT_LT(testing::relativeError(x, testing::directSolve(*p.mesh, changed)), 1e-7);

        A.build(*p.mesh);  // a new pattern: a new hypre matrix
        A.fill(p.eq);
        x = p.zeros();
        solver->solve(A, p.eq.source, x);
        EXPECT_EQ(amg.setups(), 3);
        EXPECT_EQ(amg.matrixBuilds(), 2);
        EXPECT_LT(testing::relativeError(x, p.reference), 1e-7);
    }
}

// The "amg" keys of a solver's settings: the solver's own for amg, pcg's "amg" object.
nlohmann::json withAmgKeys(nlohmann::json settings, const nlohmann::json& keys) {
    nlohmann::json& target = settings["type"] == "amg" ? settings : settings["amg"];
    if (target.is_null()) target = nlohmann::json::object();
    target.update(keys);
    return settings;
}

TEST(Amg, AReusedHierarchyStillReachesTheToleranceOfTheNewMatrix) {
    // New values that keep the surface where it is (water 1000 -> 1025 and
    // back, air as it was): the old hierarchy still fits.
    const Problem p = twoPhase(16);
    testing::TwoPhaseSettings sea;
    sea.rhoWater = 1025.0;
    const Problem salty = twoPhase(16, sea);
    for (const auto& base : {amgSolver, pcgAmg}) {
        SCOPED_TRACE(base.dump());
        linear::CsrMatrix A(*p.mesh);
        A.fill(p.eq);
        const auto solver = testing::makeSolver(withAmgKeys(base, {{"setupReuse", 3}}), "p_rgh");
        const linear::BoomerAmg& amg = hierarchyOf(*solver);
        std::vector<double> x = p.zeros();
        const linear::SolveStats first = solver->solve(A, p.eq.source, x);
        for (int k = 1; k <= 3; ++k) {
            const Problem& step = k % 2 == 1 ? salty : p;
            A.fill(step.eq);
            x = p.zeros();
            const linear::SolveStats stats = solver->solve(A, step.eq.source, x);
            EXPECT_TRUE(stats.converged);
            EXPECT_LT(stats.finalResidual, 1e-10);
            EXPECT_LT(testing::relativeError(x, step.reference), 1e-7);
            // Three sets of values served by the first set-up, the fourth set up again.
            EXPECT_EQ(amg.setups(), k < 3 ? 1 : 2) << "solve " << k;
            EXPECT_EQ(amg.reuses(), k < 3 ? k : 2) << "solve " << k;
            EXPECT_LE(stats.iterations, 1.5 * first.iterations) << "solve " << k;
        }
        EXPECT_EQ(amg.matrixBuilds(), 1);
    }
}

TEST(Amg, AReusedHierarchyThatNoLongerFitsIsSetUpAgain) {
    // A diagonal 1.5 times larger: the old hierarchy is far off.
    const Problem p = twoPhase(12);
    fvm::LduSystem changed = p.eq;
    for (double& d : changed.diag) d *= 1.5;
    const auto reference = testing::directSolve(*p.mesh, changed);
    for (const auto& base : {amgSolver, pcgAmg}) {
        SCOPED_TRACE(base.dump());
        linear::CsrMatrix A(*p.mesh);
        A.fill(p.eq);
        const auto solver = testing::makeSolver(withAmgKeys(base, {{"setupReuse", 10}}), "p_rgh");
        const linear::BoomerAmg& amg = hierarchyOf(*solver);
        std::vector<double> x = p.zeros();
        solver->solve(A, p.eq.source, x);
        A.fill(changed);
        x = p.zeros();
        const linear::SolveStats stats = solver->solve(A, changed.source, x);
        EXPECT_TRUE(stats.converged);
        EXPECT_LT(testing::relativeError(x, reference), 1e-7);
        if (base["type"] == "amg") {
            EXPECT_EQ(amg.setups(), 2);  // at the first cycle that did not reduce the residual
        } else {
            // CG with the old V-cycle converges, in too many iterations: the
            // next new values get a new set-up.
            EXPECT_EQ(amg.setups(), 1);
            A.fill(p.eq);
            x = p.zeros();
            solver->solve(A, p.eq.source, x);
            EXPECT_EQ(amg.setups(), 2);
        }
    }
}

TEST(Amg, StrongThresholdFollowsTheStencilUnlessGiven) {
    const auto square = testing::unitSquare(8);
    const fvm::LduSystem eq2 = testing::poisson(*square);
    linear::CsrMatrix A2(*square);
    A2.fill(eq2);
    const Problem cube = poisson3D(6);
    auto thresholdOf = [](const nlohmann::json& settings, const linear::CsrMatrix& A, std::span<const double> b) {
        const auto solver = testing::makeSolver(settings);
        std::vector<double> x(b.size(), 0.0);
        solver->solve(A, b, x);
        return hierarchyOf(*solver).strongThreshold();
    };
    EXPECT_EQ(thresholdOf(amgSolver, A2, eq2.source), 0.25);
    EXPECT_EQ(thresholdOf(amgSolver, cube.A, cube.eq.source), 0.5);
    nlohmann::json given = amgSolver;
    given["strongThreshold"] = 0.7;
    EXPECT_EQ(thresholdOf(given, cube.A, cube.eq.source), 0.7);
    nlohmann::json pcgGiven = pcgAmg;
    pcgGiven["amg"] = {{"strongThreshold", 0.3}};
    EXPECT_EQ(thresholdOf(pcgGiven, cube.A, cube.eq.source), 0.3);
}

TEST(Amg, EverySmootherAndCoarseningConverges) {
    const Problem p = twoPhase(10);
    for (const char* smoother : {"l1GaussSeidel", "hybridGaussSeidel", "symmetricGaussSeidel",
                                 "l1SymmetricGaussSeidel", "l1Jacobi", "Chebyshev"}) {
        for (const char* coarsening : {"HMIS", "PMIS", "Falgout", "CLJP", "RugeStueben"}) {
            SCOPED_TRACE(std::string(smoother) + " " + coarsening);
            std::vector<double> x;
            const linear::SolveStats stats =
                p.solve({{"type", "pcg"}, {"preconditioner", "AMG"}, {"tolerance", 1e-9},
                         {"amg", {{"smoother", smoother}, {"coarsening", coarsening}}}},
                        x);
            EXPECT_TRUE(stats.converged);
            EXPECT_LT(testing::relativeError(x, p.reference), 1e-6);
        }
    }
    for (const nlohmann::json& extra :
         {nlohmann::json{{"aggressiveLevels", 2}}, nlohmann::json{{"cycle", "W"}}, nlohmann::json{{"sweeps", 2}},
          nlohmann::json{{"interpolation", "classical"}, {"coarsening", "Falgout"}},
          nlohmann::json{{"interpolation", "extended"}, {"pMaxElements", 0}}, nlohmann::json{{"maxLevels", 2}},
          nlohmann::json{{"aggressiveLevels", 0}, {"coarsest", "GaussianElimination"}}}) {
        SCOPED_TRACE(extra.dump());
        nlohmann::json settings = {{"type", "amg"}, {"tolerance", 1e-9}, {"maxIter", 200}};
        settings.update(extra);
        std::vector<double> x;
        const linear::SolveStats stats = p.solve(settings, x);
        EXPECT_TRUE(stats.converged);
        EXPECT_LT(testing::relativeError(x, p.reference), 1e-6);
    }
}

TEST(Amg, ClosedDomainSemidefiniteMatrixWithConsistentRightHandSide) {
    // No top: zero gradient all round, so A has the constants as its null
    // space and b sums to zero. Any solution will do; A x = b is the test.
    testing::TwoPhaseSettings closed;
    closed.openTop = false;
    auto mesh = testing::box(12, 12, 12, 1.0, 1.0, 1.0);
    const fvm::LduSystem eq = testing::twoPhasePressure(*mesh, 1.0 / 12, closed);
    linear::CsrMatrix A(*mesh);
    A.fill(eq);
    for (const auto& settings : {amgSolver, pcgAmg}) {
        SCOPED_TRACE(settings.dump());
        std::vector<double> x(static_cast<std::size_t>(mesh->nCells()), 0.0);
        const linear::SolveStats stats = testing::makeSolver(settings)->solve(A, eq.source, x);
        EXPECT_TRUE(stats.converged);
        EXPECT_LT(stats.finalResidual, 1e-10);
        for (double v : x) ASSERT_TRUE(std::isfinite(v));
    }
}

// amg and pcg+AMG on p's matrix and source both throw a RunError naming
// `equation` and saying `phrase`.
void expectRunErrorFromBoth(const Problem& p, const std::string& equation, const std::string& phrase) {
    for (const auto& settings : {amgSolver, pcgAmg}) {
        SCOPED_TRACE(settings.dump());
        std::vector<double> x = p.zeros();
        try {
            testing::makeSolver(settings, equation)->solve(p.A, p.eq.source, x);
            ADD_FAILURE() << "expected a RunError";
        } catch (const RunError& e) {
            EXPECT_THAT(e.what(), HasSubstr(equation));
            EXPECT_THAT(e.what(), HasSubstr(phrase));
        }
    }
}

TEST(Amg, IndefiniteMatrixIsARunErrorNamingTheEquation) {
    Problem p = poisson3D(6);
    // A positive diagonal that no longer dominates: indefinite.
    for (double& d : p.eq.diag) d *= 0.2;
    p.A.fill(p.eq);
    expectRunErrorFromBoth(p, "pCorr", "positive definite");
}

TEST(Amg, NegativeDiagonalOrNanIsARunError) {
    Problem p = poisson3D(6);
    fvm::LduSystem bad = p.eq;
    bad.diag[5] = -bad.diag[5];
    p.A.fill(bad);
    expectRunErrorFromBoth(p, "p_rgh", "row 5");
    p.A.fill(p.eq);
    std::vector<double> b = p.eq.source;
    b[3] = std::nan("");
    for (const auto& settings : {amgSolver, pcgAmg}) {
        std::vector<double> x = p.zeros();
        EXPECT_THROW(testing::makeSolver(settings)->solve(p.A, b, x), RunError);
    }
}

std::string inputErrorOf(const nlohmann::json& settings) {
    try {
        testing::makeSolver(settings);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Amg, BadSettingsAreInputErrorsNamingTheKey) {
    auto amg = [](const char* key, const nlohmann::json& value) {
        nlohmann::json s = {{"type", "amg"}};
        s[key] = value;
        return inputErrorOf(s);
    };
    EXPECT_THAT(amg("sweeps", 0), HasSubstr("solvers.p.sweeps"));
    EXPECT_THAT(amg("strongThreshold", 1.5), HasSubstr("solvers.p.strongThreshold"));
    EXPECT_THAT(amg("strongThreshold", 0), HasSubstr("strongThreshold"));
    EXPECT_THAT(amg("maxLevels", 1), HasSubstr("solvers.p.maxLevels"));
    EXPECT_THAT(amg("aggressiveLevels", 25), HasSubstr("solvers.p.aggressiveLevels"));
    EXPECT_THAT(amg("pMaxElements", -1), HasSubstr("pMaxElements"));
    EXPECT_THAT(amg("coarsening", "hmis"), HasSubstr("did you mean \"HMIS\""));
    EXPECT_THAT(amg("smoother", "GaussSeidel"), HasSubstr("solvers.p.smoother"));
    EXPECT_THAT(amg("cycle", "F"), HasSubstr("solvers.p.cycle"));
    EXPECT_THAT(amg("coarsest", "LU"), HasSubstr("solvers.p.coarsest"));
    EXPECT_THAT(amg("sweep", 2), HasSubstr("did you mean \"sweeps\""));
    EXPECT_THAT(amg("relTol", 2.0), HasSubstr("relTol"));
    EXPECT_THAT(amg("setupReuse", 0), HasSubstr("solvers.p.setupReuse"));
    EXPECT_THAT(amg("setupReuseGrowth", 0.5), HasSubstr("solvers.p.setupReuseGrowth"));

    EXPECT_THAT(inputErrorOf({{"type", "pcg"}, {"preconditioner", "AMG"}, {"amg", {{"sweeps", 0}}}}),
                HasSubstr("solvers.p.amg.sweeps"));
    EXPECT_THAT(inputErrorOf({{"type", "pcg"}, {"preconditioner", "AMG"}, {"amg", {{"tolerance", 1e-6}}}}),
                HasSubstr("solvers.p.amg"));  // the iteration control is pcg's
    EXPECT_THAT(inputErrorOf({{"type", "pcg"}, {"preconditioner", "DIC"}, {"amg", {{"sweeps", 2}}}}),
                HasSubstr("solvers.p.amg"));
    EXPECT_THAT(inputErrorOf({{"type", "pcg"}, {"preconditioner", "amg"}}), HasSubstr("did you mean \"AMG\""));
    EXPECT_EQ(inputErrorOf({{"type", "pcg"}, {"preconditioner", "AMG"}, {"amg", {{"coarsening", "PMIS"}}}}), "");
}

}  // namespace
}  // namespace numels
