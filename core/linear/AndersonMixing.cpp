#include "linear/AndersonMixing.hpp"

#include "linear/VectorOps.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/Threads.hpp"

#include <algorithm>

namespace numels::linear {

namespace {
// Directions of the difference matrix with a singular value below this
// fraction of the largest are dropped (the Gram matrix squares the ratio):
// near convergence the differences become nearly parallel, and a tiny
// direction would otherwise take a huge coefficient.
constexpr double gramThreshold = 1e-10;
}  // namespace

AndersonMixing::AndersonMixing(int depth, Index n, const parallel::Communicator& comm)
    : depth_(std::clamp(depth, 0, maxDepth)), n_(n), comm_(comm) {
    dF_.assign(depth_, std::vector<double>(n, 0.0));
    dG_.assign(depth_, std::vector<double>(n, 0.0));
    if (depth_ > 0) {
        fPrevious_.assign(n, 0.0);
        gPrevious_.assign(n, 0.0);
    }
    gram_ = SmallMatrix::Zero(depth_, depth_);
    sums_.assign(2 * static_cast<std::size_t>(depth_), 0.0);
}

void AndersonMixing::restart() {
    stored_ = 0;
    newest_ = -1;
    hasPrevious_ = false;
}

void AndersonMixing::next(std::span<double> x, std::span<const double> f) {
    if (depth_ == 0) {
        parallel::forEach(n_, [&](Index i) { x[i] += f[i]; });
        return;
    }
    if (!hasPrevious_) {
        parallel::forEach(n_, [&](Index i) {
            fPrevious_[i] = f[i];
            gPrevious_[i] = x[i] + f[i];
            x[i] = gPrevious_[i];
        });
        hasPrevious_ = true;
        return;
    }
    newest_ = (newest_ + 1) % depth_;
    stored_ = std::min(stored_ + 1, depth_);
    std::vector<double>& dF = dF_[newest_];
    std::vector<double>& dG = dG_[newest_];
    parallel::forEach(n_, [&](Index i) {
        const double g = x[i] + f[i];
        dF[i] = f[i] - fPrevious_[i];
        dG[i] = g - gPrevious_[i];
        fPrevious_[i] = f[i];
        gPrevious_[i] = g;
    });

    // The new row of the Gram matrix and the right-hand side, summed over the ranks at once.
    const std::span<const double> fNow = f.first(n_);
    for (int j = 0; j < stored_; ++j) {
        sums_[j] = dot(dF, dF_[j]);
        sums_[stored_ + j] = dot(dF_[j], fNow);
    }
    comm_.sum(std::span<double>(sums_.data(), 2 * static_cast<std::size_t>(stored_)));
    for (int j = 0; j < stored_; ++j) gram_(newest_, j) = gram_(j, newest_) = sums_[j];

    const SmallMatrix gram = gram_.topLeftCorner(stored_, stored_);
    SmallVector rhs(stored_);
    for (int j = 0; j < stored_; ++j) rhs[j] = sums_[stored_ + j];
    Eigen::CompleteOrthogonalDecomposition<SmallMatrix> solver(stored_, stored_);
    solver.setThreshold(gramThreshold);
    solver.compute(gram);
    const SmallVector gamma = solver.solve(rhs);

    parallel::forEach(n_, [&](Index i) {
        double value = gPrevious_[i];
        for (int j = 0; j < stored_; ++j) value -= gamma[j] * dG_[j][i];
        x[i] = value;
    });
}

}  // namespace numels::linear
