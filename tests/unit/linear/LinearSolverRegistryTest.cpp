#include "LinearTestSupport.hpp"

#include "InputError.hpp"
#include "registry/Registry.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace numels {
namespace {

using ::testing::HasSubstr;

std::string inputErrorOf(const nlohmann::json& settings) {
    try {
        testing::makeSolver(settings);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// The 8 x 8 Poisson equation (SPD, so every solver applies) solved from zero.
struct Poisson {
    std::unique_ptr<mesh::PolyMesh> mesh = testing::unitSquare(8);
    fvm::LduSystem eq = testing::poisson(*mesh);
    linear::CsrMatrix A{*mesh};
    Poisson() { A.fill(eq); }
    linear::SolveStats solve(linear::LinearSolver& solver, std::vector<double>& x) const {
        x.assign(static_cast<std::size_t>(mesh->nCells()), 0.0);
        return solver.solve(A, eq.source, x);
    }
};

TEST(LinearSolverRegistry, CreatesEverySolverByNameAndItSolves) {
    const Poisson c;
    const auto& registry = registry::Registry<linear::LinearSolver>::instance();
    for (const char* name : {"bicgstab", "cholmod", "pcg"}) {
        SCOPED_TRACE(name);
        EXPECT_TRUE(registry.has(name));
        const auto byName = testing::makeSolver(name, "U");
        EXPECT_EQ(byName->equation(), "U");
        std::vector<double> x, y;
        const linear::SolveStats stats = c.solve(*byName, x);
        EXPECT_TRUE(stats.converged);
        EXPECT_LE(stats.finalResidual, 1e-6);  // the default tolerance
        c.solve(*testing::makeSolver({{"type", name}}), y);
        EXPECT_EQ(x, y);  // the same solver, deterministic
    }
}

TEST(LinearSolverRegistry, SettingsReachTheSolver) {
    const Poisson c;
    std::vector<double> x;
    const auto tight = testing::makeSolver({{"type", "pcg"}, {"preconditioner", "DIC"}, {"tolerance", 1e-11}}, "p");
    EXPECT_EQ(tight->equation(), "p");
    const linear::SolveStats pcg = c.solve(*tight, x);
    EXPECT_TRUE(pcg.converged);
    EXPECT_LE(pcg.finalResidual, 1e-11);
    EXPECT_LT(testing::relativeError(x, testing::directSolve(*c.mesh, c.eq)), 1e-8);

    const linear::SolveStats full = c.solve(*testing::makeSolver({{"type", "bicgstab"}, {"preconditioner", "DILU"}}), x);
    const linear::SolveStats relative = c.solve(*testing::makeSolver({{"type", "bicgstab"}, {"preconditioner", "DILU"},
                                                                      {"relTol", 0.1}, {"maxIter", 50}, {"minIter", 1}}),
                                                x);
    EXPECT_TRUE(relative.converged);
    EXPECT_LE(relative.finalResidual, 0.1 * relative.initialResidual);
    EXPECT_GT(relative.finalResidual, 1e-6);  // relTol stopped it before the default tolerance
    EXPECT_LT(relative.iterations, full.iterations);
    const linear::SolveStats capped =
        c.solve(*testing::makeSolver({{"type", "bicgstab"}, {"tolerance", 1e-14}, {"maxIter", 2}}), x);
    EXPECT_FALSE(capped.converged);
    EXPECT_EQ(capped.iterations, 2);
}

TEST(LinearSolverRegistry, UnknownPreconditionerSuggestsTheClosest) {
    const std::string pcg = inputErrorOf({{"type", "pcg"}, {"preconditioner", "dic"}});
    EXPECT_THAT(pcg, HasSubstr("did you mean \"DIC\""));
    EXPECT_THAT(pcg, HasSubstr("solvers.p.preconditioner"));
    const std::string bicgstab = inputErrorOf({{"type", "bicgstab"}, {"preconditioner", "ilu0"}});
    EXPECT_THAT(bicgstab, HasSubstr("did you mean \"ILU0\""));
    // DIC is for symmetric matrices only: not offered to bicgstab.
    EXPECT_THAT(inputErrorOf({{"type", "bicgstab"}, {"preconditioner", "DIC"}}), HasSubstr("did you mean"));
}

TEST(LinearSolverRegistry, UnknownSolverOrKeyOrBadSettingIsAnInputError) {
    EXPECT_THAT(inputErrorOf("PCG"), HasSubstr("did you mean \"pcg\""));
    EXPECT_THAT(inputErrorOf({{"type", "pcg"}, {"tolerence", 1e-6}}), HasSubstr("did you mean \"tolerance\""));
    EXPECT_THAT(inputErrorOf({{"type", "pcg"}, {"tolerance", -1.0}}), HasSubstr("tolerance"));
    EXPECT_THAT(inputErrorOf({{"type", "bicgstab"}, {"relTol", 1.5}}), HasSubstr("relTol"));
    EXPECT_THAT(inputErrorOf({{"type", "pcg"}, {"maxIter", 0}}), HasSubstr("maxIter"));
    EXPECT_THAT(inputErrorOf({{"type", "cholmod"}, {"tolerance", 1e-6}}), HasSubstr("tolerance"));
    EXPECT_THAT(inputErrorOf({{"type", "cholmod"}, {"ordering", "amd"}}), HasSubstr("did you mean \"AMD\""));
}

}  // namespace
}  // namespace numels
