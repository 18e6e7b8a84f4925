#pragma once
// bicgstab: van der Vorst's stabilised bi-conjugate gradients for a
// non-symmetric matrix, the momentum and transport equations (H. A. van der
// Vorst, SIAM J. Sci. Stat. Comput. 13, 1992; right-preconditioned as in
// Saad 2003, Algorithm 7.7, and OpenFOAM's PBiCGStab.C, so residuals
// compare). A zero inner product with the shadow residual before convergence
// is a breakdown: RunError. Runs distributed as pcg does (linear/OwnedRows:
// owned rows, halo exchanges before each product, sums over the ranks, the
// preconditioner on each rank's owned block).
//   "solvers": {"U": {"type": "bicgstab", "preconditioner": "ILU0", "tolerance": 1e-8, "relTol": 0.1}}
#include "Preconditioner.hpp"
#include "linear/IterationControl.hpp"
#include "linear/LinearSolver.hpp"
#include "linear/OwnedBlock.hpp"
#include "linear/OwnedRows.hpp"

#include <memory>
#include <vector>

namespace numels::linear {

class BiCgStab : public LinearSolver {
public:
    BiCgStab(const LinearSolverContext& context, const Dict& dict);
    static ParamSpec parameters();
    SolveStats solve(const CsrMatrix& A, std::span<const double> b, std::span<double> x) override;
    bool distributed() const override { return true; }

private:
    void resize(std::size_t n);

    IterationControl control_;
    std::string preconditionerName_;
    std::unique_ptr<Preconditioner> preconditioner_;
    // Residual r, shadow residual r0, direction p, y = M^-1 p, Ay,
    // s = r - alpha Ay, z = M^-1 s, t = A z.
    std::vector<double> r_, r0_, p_, y_, Ay_, s_, z_, t_;
    OwnedRows rows_;
    OwnedBlock block_;
};

}  // namespace numels::linear
