#include "Amg.hpp"

#include "InputError.hpp"
#include "linear/VectorOps.hpp"
#include "parallel/Threads.hpp"
#include "registry/Registrar.hpp"

#include <cstdio>
#include <stdexcept>

namespace numels::linear {

namespace {
// A V-cycle of a positive (semi)definite matrix never multiplies the
// residual by this; an indefinite one soon does.
constexpr double divergenceFactor = 1e3;

std::string show(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}
}  // namespace

Amg::Amg(const LinearSolverContext& context, const Dict& dict)
    : LinearSolver(context), control_(dict), amg_(AmgSettings(dict)) {}

ParamSpec Amg::parameters() {
    ParamSpec spec = IterationControl::parameters();
    AmgSettings::addParameters(spec);
    return spec;
}

SolveStats Amg::solve(const CsrMatrix& A, std::span<const double> b, std::span<double> x) {
    checkSizes(A, b, x);
    r_.resize(b.size());
    rows_.prepare(A);
    const std::size_t m = rows_.size();  // the rows solved here: all of them but on a distributed run
    SolveStats stats;
    rows_.exchange(x);
    A.multiply(x, r_);
    const double normFactor = A.normFactor(b, x, r_);
    A.residual(b, x, r_);
    stats.initialResidual = rows_.sumMag(r_) / normFactor;
    stats.finalResidual = stats.initialResidual;
    checkFinite("amg", stats.initialResidual);

    if (control_.carryOn(0, stats.initialResidual, stats.finalResidual)) {
        try {
            if (const Index row = amg_.setup(A); row >= 0) {
                const std::string value = A.partition() ? "not positive" : show(A.values()[A.diagSlot()[row]]);
                fail("amg", "the diagonal of row " + std::to_string(row) + " is " + value +
                                ": BoomerAMG needs a positive diagonal (is the matrix positive definite?)");
            }
            // A reused hierarchy is of other values than A's: its cycle is a
            // correction x += B r of the residual of A, with numels' product.
            bool stale = amg_.stale();
            if (!stale) amg_.start(b, x);
            do {
                const double previous = stats.finalResidual;
                if (stale) {
                    z_.resize(m);
                    amg_.precondition(rows_.owned(std::span<const double>(r_)), z_);
                    parallel::forEach(static_cast<Index>(m), [&](Index i) { x[i] += z_[i]; });
                } else {
                    amg_.cycle(rows_.owned(x));
                }
                rows_.exchange(x);
                A.residual(b, x, r_);
                stats.finalResidual = rows_.sumMag(r_) / normFactor;
                checkFinite("amg", stats.finalResidual);
                if (stale && (!(stats.finalResidual < previous) || !amg_.worthKeeping(stats.iterations + 1))) {
                    // The old hierarchy does not fit A well enough: set up for A
                    // and go on from this iterate.
                    amg_.refresh(A);
                    amg_.start(b, x);
                    stale = false;
                } else if (stats.finalResidual > divergenceFactor * stats.initialResidual) {
                    fail("amg", "the residual grew from " + show(stats.initialResidual) + " to " +
                                    show(stats.finalResidual) + " in " +
                                    std::to_string(stats.iterations + 1) +
                                    " V-cycles: the matrix is not positive definite (or b is not consistent with a "
                                    "singular one)");
                }
            } while (control_.carryOn(++stats.iterations, stats.initialResidual, stats.finalResidual));
            amg_.solved(stats.iterations);
        } catch (const RunError&) {
            throw;
        } catch (const std::runtime_error& e) {
            fail("amg", e.what());
        }
    }
    stats.converged = control_.converged(stats.initialResidual, stats.finalResidual);
    return stats;
}

namespace {
const registry::Registrar<LinearSolver, Amg> registerAmg{
    "amg", "hypre BoomerAMG algebraic multigrid, V-cycles to the tolerance (pressure on large and two-phase meshes)",
    Amg::parameters()};
}  // namespace

}  // namespace numels::linear
