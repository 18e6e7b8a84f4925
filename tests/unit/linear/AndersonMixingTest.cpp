// AndersonMixing on a small linear fixed-point map x <- x + f(x), f = c - A x
// (the Richardson iteration of A x = c): the plain iteration contracts by
// max |1 - lambda(A)| a step, the mixed one is a Krylov method and ends in
// about as many steps as A has distinct eigenvalues.
#include "linear/AndersonMixing.hpp"
#include "parallel/SerialCommunicator.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace numels::linear {
namespace {

// Eigenvalues within 0.02 and 1.2 (Gershgorin), the smallest near 0.06: the
// plain iteration contracts by about 0.94 a step.
constexpr int n = 4;
const std::array<std::array<double, n>, n> A{{{1.0, 0.2, 0.0, 0.0},
                                              {0.2, 0.6, 0.1, 0.0},
                                              {0.0, 0.1, 0.3, 0.05},
                                              {0.0, 0.0, 0.05, 0.07}}};
const std::array<double, n> c{1.0, -0.5, 0.25, 0.125};

int iterationsTo(double tolerance, int depth) {
    parallel::SerialCommunicator comm;
    AndersonMixing mixing(depth, n, comm);
    std::vector<double> x(n, 0.0), f(n, 0.0);
    for (int k = 0; k < 10000; ++k) {
        double norm = 0;
        for (int i = 0; i < n; ++i) {
            f[i] = c[i];
            for (int j = 0; j < n; ++j) f[i] -= A[i][j] * x[j];
            norm = std::max(norm, std::abs(f[i]));
        }
        if (norm < tolerance) return k;
        mixing.next(x, f);
    }
    return 10000;
}

TEST(AndersonMixing, DepthZeroIsThePlainIteration) {
    // About 0.94 a step: some 350 steps to 1e-10.
    EXPECT_GT(iterationsTo(1e-10, 0), 100);
}

TEST(AndersonMixing, EnoughHistoryEndsLikeAKrylovMethod) {
    // Four eigenvalues: four differences span the Krylov space, a few more steps for round-off.
    EXPECT_LE(iterationsTo(1e-10, n), n + 3);
}

TEST(AndersonMixing, ShortHistoryStillBeatsThePlainIteration) {
    EXPECT_LT(iterationsTo(1e-10, 2), iterationsTo(1e-10, 0) / 5);
}

TEST(AndersonMixing, RestartForgetsTheHistory) {
    parallel::SerialCommunicator comm;
    AndersonMixing mixing(3, 1, comm);
    std::vector<double> x{0.0};
    mixing.next(x, std::vector<double>{1.0});
    mixing.next(x, std::vector<double>{0.5});
    mixing.restart();
    x = {2.0};
    mixing.next(x, std::vector<double>{0.25});  // no history: the plain step
    EXPECT_DOUBLE_EQ(x[0], 2.25);
}

}  // namespace
}  // namespace numels::linear
