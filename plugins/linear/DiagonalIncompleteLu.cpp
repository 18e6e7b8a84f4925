#include "DiagonalIncompleteLu.hpp"

#include <cmath>

namespace numels::linear {

Index DiagonalIncompleteLu::factorise(const CsrMatrix& A) {
    if (transposeOf_ != A.patternId()) {
        transpose_.resize(static_cast<std::size_t>(A.nNonZeros()));
        for (Index c = 0; c < A.nRows(); ++c) transpose_[A.diagSlot()[c]] = A.diagSlot()[c];
        for (Index f = 0; f < A.nFaces(); ++f) {
            transpose_[A.upperSlot()[f]] = A.lowerSlot()[f];
            transpose_[A.lowerSlot()[f]] = A.upperSlot()[f];
        }
        rD_.resize(static_cast<std::size_t>(A.nRows()));
        transposeOf_ = A.patternId();
    }
    const auto start = A.rowStart();
    const auto col = A.columns();
    const auto a = A.values();
    const auto diag = A.diagSlot();
    // Rows in order: D_j of every j < i is final when row i needs it.
    for (Index i = 0; i < A.nRows(); ++i) {
        double d = a[diag[i]];
        for (Index k = start[i]; k < diag[i]; ++k) d -= a[k] * a[transpose_[k]] * rD_[col[k]];
        if (d == 0.0 || !std::isfinite(d)) return i;
        rD_[i] = 1.0 / d;
    }
    return -1;
}

void DiagonalIncompleteLu::apply(std::span<const double> r, std::span<double> z) {
    const auto start = matrix().rowStart();
    const auto col = matrix().columns();
    const auto a = matrix().values();
    const auto diag = matrix().diagSlot();
    const Index n = matrix().nRows();
    // (D + L) y = r, then (I + D^-1 U) z = y, in place in z.
    for (Index i = 0; i < n; ++i) {
        double s = r[i];
        for (Index k = start[i]; k < diag[i]; ++k) s -= a[k] * z[col[k]];
        z[i] = rD_[i] * s;
    }
    for (Index i = n - 1; i >= 0; --i) {
        double s = 0.0;
        for (Index k = diag[i] + 1; k < start[i + 1]; ++k) s += a[k] * z[col[k]];
        z[i] -= rD_[i] * s;
    }
}

}  // namespace numels::linear
