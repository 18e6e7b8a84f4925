#include "LinearTestSupport.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

// Count operator new in this test program: the Krylov solvers must not
// allocate once their work vectors exist (they run every time step).
namespace {
std::atomic<long> allocations{0};
}  // namespace

// Not inlined: GCC would then see free() of an operator-new pointer and warn.
__attribute__((noinline)) void* operator new(std::size_t size) {
    ++allocations;
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
__attribute__((noinline)) void* operator new[](std::size_t size) { return operator new(size); }
__attribute__((noinline)) void operator delete(void* p) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete[](void* p) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete(void* p, std::size_t) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace numels {
namespace {

TEST(LinearSolverAllocation, SecondSolveWithNewValuesAllocatesNothing) {
    const auto mesh = testing::unitSquare(8);
    fvm::LduSystem eq = testing::convectionDiffusion(*mesh, Vec3(1.0, 0.5, 0.0), 0.1);
    fvm::LduSystem pEq = testing::poisson(*mesh);
    linear::CsrMatrix A(*mesh), P(*mesh);
    const std::vector<nlohmann::json> settings{
        {{"type", "pcg"}, {"preconditioner", "DIC"}},      {{"type", "pcg"}, {"preconditioner", "diagonal"}},
        {{"type", "bicgstab"}, {"preconditioner", "ILU0"}}, {{"type", "bicgstab"}, {"preconditioner", "DILU"}},
        {{"type", "bicgstab"}, {"preconditioner", "diagonal"}},
        // hypre allocates its hierarchy with malloc in each set-up; numels'
        // side of amg allocates nothing once the hypre matrix exists.
        {{"type", "amg"}},                                 {{"type", "pcg"}, {"preconditioner", "AMG"}}};
    for (const auto& s : settings) {
        SCOPED_TRACE(s.dump());
        const bool symmetric = s["type"] != "bicgstab";
        fvm::LduSystem& e = symmetric ? pEq : eq;
        linear::CsrMatrix& M = symmetric ? P : A;
        M.fill(e);
        const long beforeCreate = allocations.load();
        const auto solver = testing::makeSolver(s);
        ASSERT_GT(allocations.load(), beforeCreate);  // the counter does count
        std::vector<double> x(static_cast<std::size_t>(mesh->nCells()), 0.0);
        solver->solve(M, e.source, x);
        for (double& d : e.diag) d *= 1.01;
        std::fill(x.begin(), x.end(), 0.0);
        const long before = allocations.load();
        M.fill(e);
        const linear::SolveStats stats = solver->solve(M, e.source, x);
        const long after = allocations.load();
        EXPECT_EQ(after - before, 0);
        EXPECT_TRUE(stats.converged);
    }
}

}  // namespace
}  // namespace numels
