#pragma once
// Diagonal (Jacobi) preconditioner: M = diag(A), z_i = r_i / a_ii.
// The cheapest choice; OpenFOAM's `diagonal`.
//   {"type": "pcg", "preconditioner": "diagonal"}
#include "Preconditioner.hpp"

#include <vector>

namespace numels::linear {

class DiagonalPreconditioner : public Preconditioner {
public:
    void apply(std::span<const double> r, std::span<double> z) override;

protected:
    Index factorise(const CsrMatrix& A) override;

private:
    std::vector<double> rD_;  ///< 1 / a_ii
};

}  // namespace numels::linear
