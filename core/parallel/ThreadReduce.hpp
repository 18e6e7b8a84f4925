#pragma once
// Global sums and maxima over [0, n) that give the same bits whatever the
// thread count: the range is cut into chunks whose size depends on n only,
// each chunk is summed in index order (in parallel), and the chunk sums are
// added in chunk order. A range of at most `minChunk` items is one chunk: the
// plain serial sum.
//
// These are the process-local halves of the global reductions (linear-solver
// dot products, residual norms, the Courant number, volume sums); with domain
// decomposition each call site wraps its result in the communicator's
// all-reduce.
//   const double rr = parallel::sum(n, [&](Index i) { return r[i] * r[i]; });
#include "Types.hpp"
#include "parallel/Threads.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace numels::parallel {

/// Smallest chunk; at most maxChunks chunks (chunks grow beyond that).
inline constexpr Index minChunk = 1024;
inline constexpr Index maxChunks = 256;

namespace detail {

inline Index chunkSize(Index n) { return std::max(minChunk, (n + maxChunks - 1) / maxChunks); }

/// combine(acc, term(i)) over each chunk in order, then over the chunk results in order.
template <class Term, class Combine>
inline double reduce(Index n, double identity, Term&& term, Combine&& combine) {
    if (n <= minChunk) {
        double acc = identity;
        for (Index i = 0; i < n; ++i) acc = combine(acc, term(i));
        return acc;
    }
    const Index size = chunkSize(n);
    const Index nChunks = (n + size - 1) / size;
    std::array<double, maxChunks> partial;
    const auto chunk = [&](Index k) {
        double acc = identity;
        const Index end = std::min(n, (k + 1) * size);
        for (Index i = k * size; i < end; ++i) acc = combine(acc, term(i));
        partial[k] = acc;
    };
    if (runsSerially(n)) {
        for (Index k = 0; k < nChunks; ++k) chunk(k);
    } else {
        const int threads = threadCount();
#pragma omp parallel for schedule(static) num_threads(threads)
        for (Index k = 0; k < nChunks; ++k) chunk(k);
    }
    double acc = identity;
    for (Index k = 0; k < nChunks; ++k) acc = combine(acc, partial[k]);
    return acc;
}

}  // namespace detail

/// sum of term(i) over [0, n), the same for every thread count.
template <class Term> inline double sum(Index n, Term&& term) {
    return detail::reduce(n, 0.0, term, [](double a, double b) { return a + b; });
}

/// max of term(i) over [0, n) (-infinity when empty); NaN terms are passed over, as std::max does.
template <class Term> inline double max(Index n, Term&& term) {
    return detail::reduce(n, -std::numeric_limits<double>::infinity(), term,
                          [](double a, double b) { return std::max(a, b); });
}

}  // namespace numels::parallel
