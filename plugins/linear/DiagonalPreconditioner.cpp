#include "DiagonalPreconditioner.hpp"

#include <cmath>

namespace numels::linear {

Index DiagonalPreconditioner::factorise(const CsrMatrix& A) {
    rD_.resize(static_cast<std::size_t>(A.nRows()));
    const auto values = A.values();
    const auto diagSlot = A.diagSlot();
    for (Index i = 0; i < A.nRows(); ++i) {
        const double d = values[diagSlot[i]];
        if (d == 0.0 || !std::isfinite(d)) return i;
        rD_[i] = 1.0 / d;
    }
    return -1;
}

void DiagonalPreconditioner::apply(std::span<const double> r, std::span<double> z) {
    for (std::size_t i = 0; i < rD_.size(); ++i) z[i] = rD_[i] * r[i];
}

}  // namespace numels::linear
