#pragma once
// The number of threads the cell and face loops run on (OpenMP), set once per
// process: `numels run CASE --threads N` (default 1, so a run is reproducible
// and never takes every core unasked). Results do not depend on it: loops
// that write to cells gather over each cell's faces in a fixed order, and
// global sums add fixed chunks in order (ThreadReduce.hpp).
//
// forEach(n, body) is the one parallel loop: body(i) for i in [0, n), split
// statically over the threads; below `grain` items it runs on the calling
// thread (a parallel region costs a few microseconds).
#include "Export.hpp"
#include "Types.hpp"

namespace numels::parallel {

/// Sets the thread count of every later loop (and of OpenMP in libraries
/// numels calls); n >= 1.
NUMELS_API void setThreadCount(int n);
/// The thread count set by setThreadCount (1 until then).
NUMELS_API int threadCount();

/// Loops shorter than this run serially.
inline constexpr Index grain = 4096;

/// True when a loop of n items runs on the calling thread alone.
inline bool runsSerially(Index n) { return n < grain || threadCount() == 1; }

template <class Body> inline void forEach(Index n, Body&& body) {
    if (runsSerially(n)) {
        for (Index i = 0; i < n; ++i) body(i);  // a plain loop, as the compiler best optimises it
        return;
    }
    const int threads = threadCount();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (Index i = 0; i < n; ++i) body(i);
}

}  // namespace numels::parallel
