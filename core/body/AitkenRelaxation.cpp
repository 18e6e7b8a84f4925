#include "body/AitkenRelaxation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace numels::body {

AitkenRelaxation::AitkenRelaxation(double initialFactor, double maxFactor)
    : initialFactor_(initialFactor), maxFactor_(maxFactor), factor_(initialFactor) {
    if (!(initialFactor > 0) || !(maxFactor >= initialFactor))
        throw std::invalid_argument("AitkenRelaxation: need 0 < initialFactor <= maxFactor");
}

void AitkenRelaxation::beginStep() { first_ = true; }

void AitkenRelaxation::next(std::span<double> current, std::span<const double> mapped) {
    if (current.size() != mapped.size()) throw std::invalid_argument("AitkenRelaxation: sizes differ");
    residual_.resize(current.size());
    for (std::size_t i = 0; i < current.size(); ++i) residual_[i] = mapped[i] - current[i];
    if (first_) {
        // The last step's factor, bounded: a good guess when the coupling
        // changes slowly from step to step.
        factor_ = std::clamp(std::abs(factor_), 1e-3 * initialFactor_, maxFactor_) * (factor_ < 0 ? -1.0 : 1.0);
        first_ = false;
    } else {
        double num = 0.0, den = 0.0;
        for (std::size_t i = 0; i < residual_.size(); ++i) {
            const double change = residual_[i] - previousResidual_[i];
            num += previousResidual_[i] * change;
            den += change * change;
        }
        if (den > 0.0) factor_ = -factor_ * num / den;
    }
    for (std::size_t i = 0; i < current.size(); ++i) current[i] += factor_ * residual_[i];
    previousResidual_.swap(residual_);
}

}  // namespace numels::body
