#pragma once
// pcg: preconditioned conjugate gradients for a symmetric positive
// (semi)definite matrix, the pressure equation (Hestenes & Stiefel, J. Res.
// NBS 49, 1952; Saad 2003, Algorithm 9.1; the loop of OpenFOAM's PCG.C, so
// iteration counts and residuals compare). A semidefinite matrix (closed
// domain) is fine when b is consistent. A negative curvature p.Ap < 0 (an
// indefinite or non-symmetric matrix) throws RunError. On a distributed run
// the iteration is over the owned rows of every rank: ghost values of the
// search direction come by halo exchange before each product, sums through
// the communicator, and DIC or diagonal factorises each rank's owned block
// (block Jacobi, as OpenFOAM's processor-local DIC), so the iteration count
// grows a little with the ranks; the solution leaves with its ghosts current.
// "AMG" is one hypre BoomerAMG V-cycle (AmgPreconditioner.hpp) whose keys go
// in the "amg" object; it keeps the iteration count nearly independent of
// the mesh size where DIC's doubles with each refinement, and, its hierarchy
// being global over the ranks, of the number of ranks.
//   "solvers": {"p": {"type": "pcg", "preconditioner": "DIC", "tolerance": 1e-7, "relTol": 0.01}}
//   "solvers": {"p_rgh": {"type": "pcg", "preconditioner": "AMG", "tolerance": 1e-7, "amg": {"strongThreshold": 0.5}}}
#include "Preconditioner.hpp"
#include "linear/IterationControl.hpp"
#include "linear/LinearSolver.hpp"
#include "linear/OwnedBlock.hpp"
#include "linear/OwnedRows.hpp"

#include <memory>
#include <vector>

namespace numels::linear {

class Pcg : public LinearSolver {
public:
    Pcg(const LinearSolverContext& context, const Dict& dict);
    static ParamSpec parameters();
    SolveStats solve(const CsrMatrix& A, std::span<const double> b, std::span<double> x) override;
    bool distributed() const override { return true; }
    /// The preconditioner (for tests: AMG's set-up counters).
    const Preconditioner& preconditioner() const { return *preconditioner_; }

private:
    IterationControl control_;
    std::string preconditionerName_;
    std::unique_ptr<Preconditioner> preconditioner_;
    std::vector<double> r_, w_, p_;  ///< residual, preconditioned residual / A p, search direction
    OwnedRows rows_;
    OwnedBlock block_;
};

}  // namespace numels::linear
