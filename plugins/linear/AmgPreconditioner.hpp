#pragma once
// AMG preconditioner of pcg: M^-1 r is one BoomerAMG cycle from zero
// (BoomerAmg.hpp), inside numels' own CG loop, so iterations and residuals
// are counted as for DIC. The V-cycle with forward Gauss-Seidel going down
// and backward going up (every smoother offered) is a symmetric positive
// definite operator for a positive definite A, as CG needs. The hierarchy is
// set up again when A's values change (update()), on the same hypre objects,
// or kept for a few matrices ("setupReuse", BoomerAmg.hpp): CG's products use
// the current A, so an older hierarchy costs iterations, not accuracy. On a
// distributed run it is one global hierarchy over the ranks (distributed()),
// not block Jacobi.
// Its keys go in pcg's "amg" object (those of `numels list linearSolver amg`
// without the iteration control):
//   {"type": "pcg", "preconditioner": "AMG", "tolerance": 1e-7, "amg": {"coarsening": "PMIS"}}
#include "BoomerAmg.hpp"
#include "Preconditioner.hpp"

namespace numels::linear {

class AmgPreconditioner : public Preconditioner {
public:
    explicit AmgPreconditioner(const AmgSettings& settings) : amg_(settings) {}
    void apply(std::span<const double> r, std::span<double> z) override { amg_.precondition(r, z); }
    bool distributed() const override { return true; }
    void solved(int iterations) override { amg_.solved(iterations); }
    const BoomerAmg& boomerAmg() const { return amg_; }

protected:
    Index factorise(const CsrMatrix& A) override { return amg_.setup(A); }

private:
    BoomerAmg amg_;
};

}  // namespace numels::linear
