// Memory of a two-phase run: the dam break (cases/damBreak, 112 x 42 cells)
// and its 2x and 4x refinements. For each: heap bytes held per cell once the
// run is set up and after the steps (the fields, the mesh, matrices,
// factorisations and scratch), and heap allocations a time step makes in the
// step loop (TimeLoop::step, no output), counted by this program's own
// operator new after a few steps of warming up (the first steps size the
// solvers' scratch). The goal is none: every array is sized once. Libraries
// that call malloc themselves (CHOLMOD's factorisation) are not counted as
// allocations; the C heap in use (mallinfo2) shows their memory.
//   build/tests/memoryBench [STEPS] [P_RGH_SOLVER]
#include "CaseRunner.hpp"

#include <malloc.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

namespace {

std::atomic<long> allocations{0};
std::atomic<long> liveBytes{0};

void* allocate(std::size_t size) {
    void* p = std::malloc(size == 0 ? 1 : size);
    if (!p) throw std::bad_alloc();
    ++allocations;
    liveBytes += static_cast<long>(malloc_usable_size(p));
    return p;
}

void release(void* p) noexcept {
    if (!p) return;
    liveBytes -= static_cast<long>(malloc_usable_size(p));
    std::free(p);
}

// Bytes of the C heap in use, mmap-ed blocks included.
double cHeap() {
    const auto m = mallinfo2();
    return static_cast<double>(m.uordblks + m.hblkhd);
}

}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }

using namespace numels;

int main(int argc, char** argv) {
    const int steps = argc > 1 ? std::stoi(argv[1]) : 20;
    const std::string solver = argc > 2 ? argv[2] : "cholmod";
    constexpr int warmUp = 5;
    std::printf("damBreak, p_rgh by %s: %d warm-up steps, then %d counted\n\n", solver.c_str(), warmUp, steps);
    std::printf("| cells | heap bytes/cell after set-up | after the steps | C heap in use, bytes/cell | "
                "allocations/step | bytes allocated/step |\n");
    std::printf("|---|---|---|---|---|---|\n");
    for (const int factor : {1, 2, 4}) {
        const long before = liveBytes;
        const double heapBefore = cHeap();
        verification::TwoPhaseRun run("damBreak",
                                      {"mesh.refinement=" + std::to_string(factor), "time.endTime=10",
                                       "solvers.p_rgh={\"type\": \"" + solver + "\"}"},
                                      std::filesystem::temp_directory_path() / "numels_memoryBench");
        const double cells = static_cast<double>(run.mesh->nCells());
        const long setUp = liveBytes - before;
        for (int i = 0; i < warmUp; ++i) run.loop->step();
        const long count0 = allocations;
        long allocatedBytes = 0;
        for (int i = 0; i < steps; ++i) {
            const long live0 = liveBytes;
            run.loop->step();
            allocatedBytes += std::max(0L, liveBytes - live0);
        }
        const double perStep = static_cast<double>(allocations - count0) / steps;
        const double heap = cHeap() - heapBefore;
        std::printf("| %.0f | %.0f | %.0f | %.0f | %.1f | %.0f |\n", cells, setUp / cells,
                    (liveBytes - before) / cells, heap / cells, perStep, static_cast<double>(allocatedBytes) / steps);
    }
    return 0;
}
