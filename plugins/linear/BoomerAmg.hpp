#pragma once
// hypre's BoomerAMG (V. E. Henson & U. M. Yang, Appl. Numer. Math. 41, 2002;
// hypre 2.26 reference manual, HYPRE_parcsr_ls.h) on a CsrMatrix: classical
// algebraic multigrid, coarse grids chosen from the matrix's strong
// connections (|a_ij| >= strongThreshold max_k |a_ik|), interpolation from
// the matrix, Galerkin coarse operators P^T A P, smoothing on every level
// and on the coarsest (at most 9 points) two symmetric sweeps. Used by the `amg` solver (V-cycles
// as the iteration) and by pcg's `AMG` preconditioner (one V-cycle as M^-1);
// both take the keys of AmgSettings::parameters():
//   {"type": "amg", "coarsening": "HMIS", "smoother": "l1GaussSeidel", "tolerance": 1e-7}
//   {"type": "pcg", "preconditioner": "AMG", "amg": {"strongThreshold": 0.5}}
//
// The hypre matrix and vectors are built once per pattern (CsrMatrix::patternId)
// and refilled in place when the values change; the hierarchy is set up again
// only when the values change (CsrMatrix::valuesId), on the same hypre solver
// object. hypre's types stay in the .cpp (its headers bring mpi.h).
//
// A distributed matrix (parallel/MeshPartition.hpp) is one hypre matrix on
// the matrix's communicator (HypreSession.hpp): rank r holds the global rows
// [first_r, first_r + nOwned_r), first_r the sum of the owned-row counts of
// the ranks before it, its owned rows in local order; a ghost column gets
// its owner's global row number by a halo exchange (as a double: exact below
// 2^53). The hierarchy is global, so the cycles do not degrade with the
// ranks as block Jacobi does. Every call is collective: whether to build or
// set up is agreed over the ranks (a rank whose values did not change sets
// up with the others).
//
// Set-up reuse (setupReuse > 1): while the pattern stays, a hierarchy serves
// up to setupReuse sets of values (two-phase steps, whose 1/rho moves
// little), the hypre matrix and the hierarchy left at the values of the
// set-up. The solvers keep the current matrix for their residuals, so the
// old hierarchy is only a preconditioner (a symmetric positive definite one
// for CG) and the solve still meets its tolerance; a solve that takes more
// than setupReuseGrowth times the iterations of the solve after the set-up
// ends the reuse (amg also ends it at once when a cycle fails to reduce
// the residual).
#include "dictionary/Dict.hpp"
#include "linear/CsrMatrix.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace numels::linear {

/// The BoomerAMG parameters of case.json, checked, as hypre's numbers.
struct AmgSettings {
    /// Reads a dictionary validated against parameters(); a bad value is an
    /// InputError naming its key.
    explicit AmgSettings(const Dict& dict);
    /// coarsening, interpolation, interpolationMaxElements, smoother, sweeps,
    /// strongThreshold, maxLevels, aggressiveLevels, cycle, coarsest,
    /// setupReuse, setupReuseGrowth.
    static ParamSpec parameters();
    /// Appends those keys to a solver's spec.
    static void addParameters(ParamSpec& spec);

    int coarsenType;
    int interpType;
    int interpMaxElements;
    int relaxDown, relaxUp;  ///< hypre relax types of the down and up sweeps
    int sweeps;
    std::optional<double> strongThreshold;  ///< absent: chosen from the matrix's stencil
    int maxLevels;
    int aggressiveLevels;
    int cycleType;  ///< 1 V, 2 W
    bool coarsestElimination;  ///< Gaussian elimination on the coarsest level, else two smoother sweeps
    int setupReuse;            ///< sets of values one hierarchy serves (1: set up for every new one)
    double setupReuseGrowth;   ///< the reuse ends after a solve with more than this times the first's iterations
};

class BoomerAmg {
public:
    explicit BoomerAmg(const AmgSettings& settings);
    ~BoomerAmg();
    BoomerAmg(const BoomerAmg&) = delete;
    BoomerAmg& operator=(const BoomerAmg&) = delete;

    /// Make the hierarchy ready for A: set up unless A's pattern and values
    /// are those of the last call or the hierarchy is reused for them
    /// (setupReuse). Returns the first row (global number) whose diagonal is
    /// not positive and finite on any rank (no set-up then: AMG needs a
    /// positive diagonal), or -1. Collective. Throws std::runtime_error when
    /// hypre reports an error.
    Index setup(const CsrMatrix& A);
    /// Set up for A's values now (after setup(A) gave a stale hierarchy).
    void refresh(const CsrMatrix& A);
    /// The hierarchy is of other values than those of the last setup(A).
    bool stale() const { return stale_; }
    /// Whether a stale hierarchy may go on after this many iterations of a
    /// solve (at most setupReuseGrowth times those after its set-up).
    bool worthKeeping(int iterations) const;
    /// The iterations a solve took with the hierarchy: after a set-up the
    /// reference, after a reuse maybe the end of the reuse (worthKeeping).
    void solved(int iterations);

    /// Start an iteration (after a setup()): b and the initial guess x into hypre.
    void start(std::span<const double> b, std::span<const double> x);
    /// One cycle on the iterate (x <- x + B (b - A x)); the iterate into x.
    void cycle(std::span<double> x);
    /// z = one cycle from z = 0 for A z = r: the preconditioner M^-1 r.
    void precondition(std::span<const double> r, std::span<double> z);

    /// Set-ups of the hierarchy so far (one per set of values without reuse).
    int setups() const { return setups_; }
    /// Sets of values solved with an earlier set of values' hierarchy.
    int reuses() const { return reuses_; }
    /// hypre matrices built so far (one per pattern).
    int matrixBuilds() const { return matrixBuilds_; }
    /// The strong threshold of the last set-up.
    double strongThreshold() const { return threshold_; }
    /// The rows of this rank in hypre's global numbering: [first, first + owned rows).
    std::int64_t firstRow() const;

private:
    struct State;  // hypre's objects, made at the first set-up
    void setupHierarchy();

    AmgSettings settings_;
    std::unique_ptr<State> state_;
    std::uint64_t builtPattern_ = 0;
    std::uint64_t seenPattern_ = 0, seenValues_ = 0;  ///< the matrix of the last setup()
    bool stale_ = false;
    bool reuseEnded_ = false;
    int valuesServed_ = 0;         ///< sets of values the current hierarchy has served
    int referenceIterations_ = 0;  ///< of the first solve after the set-up
    int setups_ = 0;
    int reuses_ = 0;
    int matrixBuilds_ = 0;
    double threshold_ = 0.0;
};

}  // namespace numels::linear
