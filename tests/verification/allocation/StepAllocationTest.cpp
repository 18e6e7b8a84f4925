// A time step allocates nothing on the C++ heap once the run is set up (the
// step loop of DESIGN.md §8): every work array is sized once. This program
// replaces the global operator new to count the allocations made inside
// TimeLoop::step() after two warm-up steps, for the incompressible cavity
// (Crank-Nicolson, Gamma, bicgstab for U and cholmod for p) and the alpha
// transport of the shear flow (CICSAM, Crank-Nicolson). CHOLMOD's own
// workspace comes from malloc and is not counted here.
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
    if (counting) ++allocations;
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace numels::verification {
namespace {

template <class Run> long allocationsInSteps(Run& r, int steps) {
    for (int i = 0; i < 2; ++i) r.loop->step();  // first use sizes the scratch arrays
    allocations = 0;
    counting = true;
    for (int i = 0; i < steps; ++i) r.loop->step();
    counting = false;
    return allocations;
}

TEST(StepAllocation, IncompressibleStepAllocatesNothing) {
    FlowRun r("cavity", {"mesh.blocks.0.cells=[16,16,1]", "solvers.steadyTolerance=0", "output.functions=[]"});
    EXPECT_EQ(allocationsInSteps(r, 5), 0);
}

TEST(StepAllocation, AlphaTransportStepAllocatesNothing) {
    AlphaRun r("shearFlow", {"mesh.blocks.0.cells=[16,16,1]"});
    EXPECT_EQ(allocationsInSteps(r, 5), 0);
}

TEST(StepAllocation, TheCounterCounts) {
    counting = true;
    allocations = 0;
    auto* v = new std::vector<double>(10);
    counting = false;
    delete v;
    EXPECT_EQ(allocations, 2);  // the vector object and its storage
}

}  // namespace
}  // namespace numels::verification
