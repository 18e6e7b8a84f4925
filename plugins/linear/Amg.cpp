#include "Amg.hpp"

#include "InputError.hpp"
#include "linear/VectorOps.hpp"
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
    SolveStats stats;
    A.multiply(x, r_);
    const double normFactor = A.normFactor(b, x, r_);
    A.residual(b, x, r_);
    stats.initialResidual = sumMag(r_) / normFactor;
    stats.finalResidual = stats.initialResidual;
    checkFinite("amg", stats.initialResidual);

    if (control_.carryOn(0, stats.initialResidual, stats.finalResidual)) {
        try {
            if (const Index row = amg_.setup(A); row >= 0)
                fail("amg", "the diagonal of row " + std::to_string(row) + " is " + show(A.values()[A.diagSlot()[row]]) +
                                ": BoomerAMG needs a positive diagonal (is the matrix positive definite?)");
            amg_.start(b, x);
            do {
                amg_.cycle(x);
                A.residual(b, x, r_);
                stats.finalResidual = sumMag(r_) / normFactor;
                checkFinite("amg", stats.finalResidual);
                if (stats.finalResidual > divergenceFactor * stats.initialResidual)
                    fail("amg", "the residual grew from " + show(stats.initialResidual) + " to " +
                                    show(stats.finalResidual) + " in " +
                                    std::to_string(stats.iterations + 1) +
                                    " V-cycles: the matrix is not positive definite (or b is not consistent with a "
                                    "singular one)");
            } while (control_.carryOn(++stats.iterations, stats.initialResidual, stats.finalResidual));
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
