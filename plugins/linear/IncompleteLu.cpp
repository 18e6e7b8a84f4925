#include "IncompleteLu.hpp"

#include <cmath>

namespace numels::linear {

Index IncompleteLu::factorise(const CsrMatrix& A) {
    const auto start = A.rowStart();
    const auto col = A.columns();
    const auto diag = A.diagSlot();
    const Index n = A.nRows();
    lu_.assign(A.values().begin(), A.values().end());
    invDiag_.resize(static_cast<std::size_t>(n));
    slotOfColumn_.assign(static_cast<std::size_t>(n), -1);
    for (Index i = 0; i < n; ++i) {
        for (Index k = start[i]; k < start[i + 1]; ++k) slotOfColumn_[col[k]] = k;
        // Columns j < i in increasing order: l_ij is final once the rows
        // above have updated it, and row j of U is complete.
        for (Index k = start[i]; k < diag[i]; ++k) {
            const Index j = col[k];
            lu_[k] *= invDiag_[j];
            for (Index m = diag[j] + 1; m < start[j + 1]; ++m) {
                const Index slot = slotOfColumn_[col[m]];
                if (slot >= 0) lu_[slot] -= lu_[k] * lu_[m];
            }
        }
        for (Index k = start[i]; k < start[i + 1]; ++k) slotOfColumn_[col[k]] = -1;
        const double pivot = lu_[diag[i]];
        if (pivot == 0.0 || !std::isfinite(pivot)) return i;
        invDiag_[i] = 1.0 / pivot;
    }
    return -1;
}

void IncompleteLu::apply(std::span<const double> r, std::span<double> z) {
    const auto start = matrix().rowStart();
    const auto col = matrix().columns();
    const auto diag = matrix().diagSlot();
    const Index n = matrix().nRows();
    for (Index i = 0; i < n; ++i) {
        double s = r[i];
        for (Index k = start[i]; k < diag[i]; ++k) s -= lu_[k] * z[col[k]];
        z[i] = s;
    }
    for (Index i = n - 1; i >= 0; --i) {
        double s = z[i];
        for (Index k = diag[i] + 1; k < start[i + 1]; ++k) s -= lu_[k] * z[col[k]];
        z[i] = s * invDiag_[i];
    }
}

}  // namespace numels::linear
