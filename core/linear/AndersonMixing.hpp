#pragma once
// Anderson acceleration of a fixed-point iteration x <- x + f(x) (Anderson
// 1965; Walker & Ni 2011, "type II"). With the last m corrections f_j and
// iterates g_j = x_j + f_j, the next iterate is
//     gamma   = argmin || f_k - sum_j gamma_j (f_{j+1} - f_j) ||_2,
//     x_{k+1} = g_k - sum_j gamma_j (g_{j+1} - g_j):
// the combination whose linearised correction is least-squares smallest. On
// a linear map it is a Krylov method (GMRES-like); numels' alpha equation
// uses it on its frozen-weight corrections (AlphaEquation.hpp), where the
// plain iteration converges linearly.
//
// The dot products are chunked sums (the same bits for any thread count) and
// one sum over the ranks a call; the small least-squares problem is solved
// alike on every rank, so every rank takes the same combination.
//   linear::AndersonMixing mixing(3, mesh.nOwnedCells(), mesh.communicator());
//   mixing.restart();                        // a new fixed-point problem
//   for (...) { f = correction(x); mixing.next(x, f); }
#include "Export.hpp"
#include "Types.hpp"

#include <Eigen/Dense>

#include <span>
#include <vector>

namespace numels::parallel {
class Communicator;
}

namespace numels::linear {

class NUMELS_API AndersonMixing {
public:
    /// The most differences kept: the small least-squares problem lives on the stack.
    static constexpr int maxDepth = 8;
    /// `depth` differences are kept (0: the plain iteration x + f; at most maxDepth); `n` entries are mixed.
    AndersonMixing(int depth, Index n, const parallel::Communicator& comm);

    /// Forgets the history: the next call starts a new problem.
    void restart();
    /// x <- the next iterate from x and its correction f (entries [0, n) read and written).
    void next(std::span<double> x, std::span<const double> f);

    int depth() const { return depth_; }

private:
    int depth_;
    Index n_;
    const parallel::Communicator& comm_;
    std::vector<std::vector<double>> dF_, dG_;  ///< ring of differences f_{j+1} - f_j, g_{j+1} - g_j
    std::vector<double> fPrevious_, gPrevious_;
    int stored_ = 0, newest_ = -1;
    bool hasPrevious_ = false;
    using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, maxDepth, maxDepth>;
    using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, maxDepth, 1>;
    SmallMatrix gram_;  ///< gram_(i, j) = dF_i . dF_j over the ring slots
    std::vector<double> sums_;
};

}  // namespace numels::linear
