#pragma once
// ILU(0): incomplete LU factorisation on A's own pattern (no fill-in),
// A ~ L U with L unit lower triangular (Saad, Iterative Methods for Sparse
// Linear Systems, 2nd ed., 2003, Algorithm 10.4, the IKJ variant). Stronger
// than DILU on meshes where three cells can be mutually adjacent (tetrahedra,
// polyhedra); the same on hex meshes.
//   {"type": "bicgstab", "preconditioner": "ILU0"}
#include "Preconditioner.hpp"

#include <vector>

namespace numels::linear {

class IncompleteLu : public Preconditioner {
public:
    void apply(std::span<const double> r, std::span<double> z) override;

protected:
    Index factorise(const CsrMatrix& A) override;

private:
    std::vector<double> lu_;        ///< L (strict lower) and U (upper) on A's slots
    std::vector<double> invDiag_;   ///< 1 / u_ii
    std::vector<Index> slotOfColumn_;  ///< work: slot of column j in the current row, or -1
};

}  // namespace numels::linear
