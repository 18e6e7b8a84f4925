#pragma once
// A preconditioner M ~ A of the Krylov solvers (pcg, bicgstab): z = M^-1 r.
// diagonal, DIC/DILU, ILU0 (Preconditioner::make), and for pcg AMG (one
// BoomerAMG V-cycle, AmgPreconditioner.hpp).
// Not a registry family: a solver picks one by the name in its
// "preconditioner" key (a ParamSpec choice, so a misspelling gets "did you
// mean"). update() refactorises only when A's pattern or values changed and
// keeps its arrays between solves (no allocation per time step). On a
// distributed run the solver gives each rank's owned block (OwnedBlock.hpp:
// block Jacobi) to a local preconditioner, and the whole distributed matrix
// to a distributed() one (AMG, on hypre's communicator).
//   {"type": "pcg", "preconditioner": "DIC"}
#include "linear/CsrMatrix.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace numels::linear {

class Preconditioner {
public:
    virtual ~Preconditioner() = default;
    /// Factorise A unless its pattern and values are those of the last call
    /// (a distributed() one decides that itself, with the other ranks).
    /// Returns the first row with a zero or non-finite pivot (the solver
    /// throws RunError naming its equation), or -1.
    Index update(const CsrMatrix& A);
    /// Whether it takes a distributed matrix whole (every rank's owned rows,
    /// update() and apply() collective) instead of each rank's owned block.
    virtual bool distributed() const { return false; }
    /// The iterations of the solve it preconditioned (AMG's set-up reuse).
    virtual void solved(int /*iterations*/) {}
    /// z = M^-1 r (r and z distinct). Not const: AMG's cycle works in hypre's
    /// own vectors.
    virtual void apply(std::span<const double> r, std::span<double> z) = 0;

    /// "diagonal", "DIC", "DILU", "ILU0"; anything else throws std::invalid_argument
    /// (the solver's ParamSpec has already checked the name).
    static std::unique_ptr<Preconditioner> make(const std::string& name);

protected:
    /// Compute the factors of A; returns the first row with a bad pivot, or -1.
    virtual Index factorise(const CsrMatrix& A) = 0;
    /// The matrix of the last update() (set even when the factors are reused:
    /// a copy of a matrix has its ids, and the original may be gone).
    const CsrMatrix& matrix() const { return *matrix_; }

private:
    const CsrMatrix* matrix_ = nullptr;
    std::uint64_t patternId_ = 0;
    std::uint64_t valuesId_ = 0;
};

}  // namespace numels::linear
