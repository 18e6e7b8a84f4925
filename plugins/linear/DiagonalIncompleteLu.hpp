#pragma once
// Diagonal incomplete LU: M = (D + L) D^-1 (D + U), with L, U the strict
// triangles of A and D the diagonal that makes diag(M) = diag(A) on A's pattern,
//     D_i = a_ii - sum_{j<i} a_ij a_ji / D_j.
// For a symmetric A this is diagonal incomplete Cholesky. OpenFOAM's DIC and
// DILU (DICPreconditioner.C, DILUPreconditioner.C), which store only D;
// equal to IC(0)/ILU(0) when no three cells are mutually adjacent (hex meshes).
//   {"type": "pcg", "preconditioner": "DIC"}   {"type": "bicgstab", "preconditioner": "DILU"}
#include "Preconditioner.hpp"

#include <vector>

namespace numels::linear {

class DiagonalIncompleteLu : public Preconditioner {
public:
    void apply(std::span<const double> r, std::span<double> z) override;

protected:
    Index factorise(const CsrMatrix& A) override;

private:
    std::vector<Index> transpose_;  ///< slot of a_ji for the slot of a_ij
    std::vector<double> rD_;        ///< 1 / D_i
    std::uint64_t transposeOf_ = 0; ///< patternId transpose_ was built for
};

}  // namespace numels::linear
