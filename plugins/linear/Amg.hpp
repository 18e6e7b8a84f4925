#pragma once
// amg: hypre's BoomerAMG as the solver (BoomerAmg.hpp), V-cycles repeated
// until numels' normalised residual meets tolerance or relTol
// (IterationControl), one iteration a cycle, as OpenFOAM's GAMG counts, so
// the logs compare. For the pressure equation of large 3-D meshes and of two
// phases, whose matrix changes every step: the set-up is redone only when
// the values change and the hypre objects are kept. A non-positive diagonal,
// a non-finite residual or a residual that grows a thousandfold (the matrix
// is not positive definite) throws RunError naming the equation. A
// semidefinite matrix (a closed domain) with a consistent right-hand side
// converges to one of its solutions. On a distributed run the V-cycle is
// hypre's over every rank's owned rows (one global hierarchy), the residual
// numels' after a halo exchange. With "setupReuse" > 1 a hierarchy serves
// the next matrices too (BoomerAmg.hpp); a cycle of an old hierarchy that
// does not reduce the residual sets it up again for the current matrix.
//   "solvers": {"p_rgh": {"type": "amg", "tolerance": 1e-7, "relTol": 0.01}}
//   {"type": "amg", "coarsening": "PMIS", "aggressiveLevels": 1, "smoother": "Chebyshev", "strongThreshold": 0.5}
// `numels list linearSolver amg` prints every key. Debian's hypre needs MPI:
// without an MPI launcher the first AMG solver starts it as a singleton
// (HypreSession.hpp).
#include "BoomerAmg.hpp"
#include "linear/IterationControl.hpp"
#include "linear/LinearSolver.hpp"
#include "linear/OwnedRows.hpp"

#include <vector>

namespace numels::linear {

class Amg : public LinearSolver {
public:
    Amg(const LinearSolverContext& context, const Dict& dict);
    static ParamSpec parameters();
    SolveStats solve(const CsrMatrix& A, std::span<const double> b, std::span<double> x) override;
    bool distributed() const override { return true; }

    /// The hierarchy (set-ups, matrix builds, threshold), for tests.
    const BoomerAmg& boomerAmg() const { return amg_; }

private:
    IterationControl control_;
    BoomerAmg amg_;
    std::vector<double> r_;  ///< residual
    std::vector<double> z_;  ///< correction of a reused hierarchy's cycle
    OwnedRows rows_;
};

}  // namespace numels::linear
