#pragma once
// The few vector reductions and updates the Krylov solvers need, inline.
// The sums are parallel::sum (fixed chunks added in order: the same bits for
// any thread count); with domain decomposition these are the calls that go
// through the communicator (DESIGN.md §8).
#include "Types.hpp"
#include "parallel/ThreadReduce.hpp"

#include <cmath>
#include <cstddef>
#include <span>

namespace numels::linear {

inline double dot(std::span<const double> a, std::span<const double> b) {
    return parallel::sum(static_cast<Index>(a.size()), [&](Index i) { return a[i] * b[i]; });
}

/// sum |a_i|: the numerator of the normalised residual.
inline double sumMag(std::span<const double> a) {
    return parallel::sum(static_cast<Index>(a.size()), [&](Index i) { return std::abs(a[i]); });
}

}  // namespace numels::linear
