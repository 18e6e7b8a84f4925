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
    /// strongThreshold, maxLevels, aggressiveLevels, cycle.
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
};

class BoomerAmg {
public:
    explicit BoomerAmg(const AmgSettings& settings);
    ~BoomerAmg();
    BoomerAmg(const BoomerAmg&) = delete;
    BoomerAmg& operator=(const BoomerAmg&) = delete;

    /// Set up the hierarchy for A unless A's pattern and values are those of
    /// the last set-up. Returns the first row whose diagonal is not positive
    /// and finite (no set-up then: AMG needs a positive diagonal), or -1.
    /// Throws std::runtime_error when hypre reports an error.
    Index setup(const CsrMatrix& A);

    /// Start an iteration (after a setup()): b and the initial guess x into hypre.
    void start(std::span<const double> b, std::span<const double> x);
    /// One cycle on the iterate (x <- x + B (b - A x)); the iterate into x.
    void cycle(std::span<double> x);
    /// z = one cycle from z = 0 for A z = r: the preconditioner M^-1 r.
    void precondition(std::span<const double> r, std::span<double> z);

    /// Set-ups of the hierarchy so far (one per set of values).
    int setups() const { return setups_; }
    /// hypre matrices built so far (one per pattern).
    int matrixBuilds() const { return matrixBuilds_; }
    /// The strong threshold of the last set-up.
    double strongThreshold() const { return threshold_; }

private:
    struct State;  // hypre's objects, made at the first set-up
    AmgSettings settings_;
    std::unique_ptr<State> state_;
    std::uint64_t builtPattern_ = 0;
    std::uint64_t setupPattern_ = 0;
    std::uint64_t setupValues_ = 0;
    int setups_ = 0;
    int matrixBuilds_ = 0;
    double threshold_ = 0.0;
};

}  // namespace numels::linear
