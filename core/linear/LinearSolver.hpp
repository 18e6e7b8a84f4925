#pragma once
// Plugin family `linearSolver`: solves A x = b for one scalar equation
// (CsrMatrix filled from the discretisation's LduSystem).
//   "solvers": {"p": {"type": "pcg", "preconditioner": "DIC", "tolerance": 1e-8},
//               "U": {"type": "bicgstab", "preconditioner": "ILU0", "relTol": 0.1}}
//
// Residual: OpenFOAM's normalised residual (lduMatrix::solverPerformance),
//     res = sum_c |b - A x|_c / normFactor,
//     normFactor = sum_c (|A x - A xRef|_c + |b - A xRef|_c) + 1e-20,
// xRef the uniform field of the average of x, normFactor from the initial
// guess; so the numbers compare with an OpenFOAM log. An iterative solver
// stops when res < tolerance, or res <= relTol * initial residual (relTol > 0),
// after at least minIter and at most maxIter iterations (IterationControl).
// Not converging is not an error (converged = false; the caller decides); a
// breakdown (zero pivot, NaN, an indefinite matrix) throws RunError naming the
// equation.
#include "Export.hpp"
#include "dictionary/Dict.hpp"
#include "linear/CsrMatrix.hpp"
#include "registry/Registry.hpp"

#include <memory>
#include <span>
#include <string>

namespace numels::linear {

struct LinearSolverContext {
    std::string equation;  ///< the field solved for ("p", "U", ...), for messages
};

struct SolveStats {
    int iterations = 0;
    double initialResidual = 0.0;  ///< normalised residual of the initial guess
    double finalResidual = 0.0;    ///< normalised residual of the solution
    bool converged = false;
};

class NUMELS_API LinearSolver {
public:
    using Context = LinearSolverContext;
    static constexpr std::string_view family = "linearSolver";
    static constexpr std::string_view familyDescription = "solver of a discretised scalar equation (solvers.<field>)";

    explicit LinearSolver(const Context& context) : equation_(context.equation) {}
    virtual ~LinearSolver() = default;
    LinearSolver(const LinearSolver&) = delete;
    LinearSolver& operator=(const LinearSolver&) = delete;

    /// Solve A x = b; x holds the initial guess on entry, the solution on exit.
    /// Sizes must match A (std::invalid_argument otherwise).
    virtual SolveStats solve(const CsrMatrix& A, std::span<const double> b, std::span<double> x) = 0;

    const std::string& equation() const { return equation_; }
    /// Whether solve() works on a distributed run's matrix (its owned rows,
    /// with halo exchanges and sums over the ranks).
    virtual bool distributed() const { return false; }

protected:
    /// Throws std::invalid_argument unless b and x have A's size, and
    /// RunError for a distributed matrix if the solver is not distributed().
    void checkSizes(const CsrMatrix& A, std::span<const double> b, std::span<const double> x) const;
    /// A RunError "linear solver <solver> for equation <equation>: <what>".
    [[noreturn]] void fail(std::string_view solver, const std::string& what) const;
    /// A RunError unless the residual is finite.
    void checkFinite(std::string_view solver, double residual) const;

private:
    std::string equation_;
};

/// The solver `settings` names for `equation`, checked against the mesh it
/// will solve on: a solver that runs on one process only, asked for on a
/// distributed mesh, is an InputError at `settings` that names those that run
/// distributed (before the run starts, not at its first solve).
NUMELS_API std::unique_ptr<LinearSolver> makeLinearSolver(const std::string& equation, const Dict& settings,
                                                          const mesh::PolyMesh& mesh);

}  // namespace numels::linear

extern template class numels::registry::Registry<numels::linear::LinearSolver>;
