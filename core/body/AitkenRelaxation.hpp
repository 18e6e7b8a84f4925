#pragma once
// Dynamic relaxation of the coupling iterations of a step (Aitken's Δ²
// method for vectors, as Küttler & Wall, Comput. Mech. 43, 2008, give it for
// fluid-structure interaction). With x_k the k-th iterate of the body state,
// x~ = G(x_k) what one flow solve and body update make of it, and the
// residual r_k = x~ - x_k:
//     w_k = -w_{k-1} (r_{k-1} . (r_k - r_{k-1})) / |r_k - r_{k-1}|^2,
//     x_{k+1} = x_k + w_k r_k.
// A light body in heavy water (added mass m_a > m) makes the plain iteration
// diverge with a factor -m_a/m; the secant estimate of w finds the factor
// that cancels it, so such a body converges in a few iterations. The first
// iteration of a step uses the last factor of the step before, bounded by
// `maxFactor` in magnitude (1 step's worth at the start of a run: `initialFactor`).
//   "coupling": {"relaxation": "aitken", "initialFactor": 0.5}
#include "Export.hpp"

#include <span>
#include <vector>

namespace numels::body {

class NUMELS_API AitkenRelaxation {
public:
    explicit AitkenRelaxation(double initialFactor = 0.5, double maxFactor = 1.0);

    /// A new step: the next call to next() is its first iteration.
    void beginStep();
    /// The next iterate from the current one and its image under the coupled
    /// map (same sizes); writes it into `current`.
    void next(std::span<double> current, std::span<const double> mapped);
    /// The factor of the last iteration (kept in a checkpoint).
    double factor() const { return factor_; }
    void setFactor(double factor) { factor_ = factor; }

private:
    double initialFactor_, maxFactor_;
    double factor_;
    bool first_ = true;
    std::vector<double> residual_, previousResidual_;
};

}  // namespace numels::body
