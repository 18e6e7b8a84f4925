#include "Pcg.hpp"

#include "linear/VectorOps.hpp"
#include "parallel/Threads.hpp"
#include "registry/Registrar.hpp"

#include <cmath>

namespace numels::linear {

Pcg::Pcg(const LinearSolverContext& context, const Dict& dict)
    : LinearSolver(context), control_(dict), preconditionerName_(dict.get<std::string>("preconditioner")),
      preconditioner_(Preconditioner::make(preconditionerName_)) {}

ParamSpec Pcg::parameters() {
    ParamSpec spec = IterationControl::parameters();
    spec.choice("preconditioner", {"DIC", "diagonal"}, "DIC",
                "DIC: diagonal incomplete Cholesky (OpenFOAM's); diagonal: Jacobi");
    return spec;
}

SolveStats Pcg::solve(const CsrMatrix& A, std::span<const double> b, std::span<double> x) {
    checkSizes(A, b, x);
    const std::size_t n = b.size();
    r_.resize(n);
    w_.resize(n);
    p_.resize(n);

    SolveStats stats;
    A.multiply(x, w_);
    const double normFactor = A.normFactor(b, x, w_);
    parallel::forEach(static_cast<Index>(n), [&](Index i) { r_[i] = b[i] - w_[i]; });
    stats.initialResidual = sumMag(r_) / normFactor;
    stats.finalResidual = stats.initialResidual;
    checkFinite("pcg", stats.initialResidual);

    if (control_.carryOn(0, stats.initialResidual, stats.finalResidual)) {
        if (const Index row = preconditioner_->update(A); row >= 0)
            fail("pcg", "zero or non-finite pivot in row " + std::to_string(row) + " of the " + preconditionerName_ +
                            " preconditioner (is the matrix positive definite?)");
        double wr = 0.0;
        do {
            const double wrOld = wr;
            preconditioner_->apply(r_, w_);
            wr = dot(w_, r_);
            if (stats.iterations == 0) {
                parallel::forEach(static_cast<Index>(n), [&](Index i) { p_[i] = w_[i]; });
            } else {
                const double beta = wr / wrOld;
                parallel::forEach(static_cast<Index>(n), [&](Index i) { p_[i] = w_[i] + beta * p_[i]; });
            }
            A.multiply(p_, w_);
            const double wp = dot(w_, p_);
            if (!(wp > 0.0)) {
                checkFinite("pcg", wp);
                // p = 0 only when M^-1 r = 0: the residual vanished (singular
                // but solved, as OpenFOAM's checkSingularity).
                if (wp == 0.0 && wr == 0.0) break;
                fail("pcg", "p.Ap = " + std::to_string(wp) + " <= 0 at iteration " +
                                std::to_string(stats.iterations + 1) +
                                ": the matrix is not positive definite (use bicgstab for a non-symmetric one)");
            }
            const double alpha = wr / wp;
            parallel::forEach(static_cast<Index>(n), [&](Index i) {
                x[i] += alpha * p_[i];
                r_[i] -= alpha * w_[i];
            });
            stats.finalResidual = sumMag(r_) / normFactor;
            checkFinite("pcg", stats.finalResidual);
        } while (control_.carryOn(++stats.iterations, stats.initialResidual, stats.finalResidual));
    }
    stats.converged = control_.converged(stats.initialResidual, stats.finalResidual);
    return stats;
}

namespace {
const registry::Registrar<LinearSolver, Pcg> registerPcg{
    "pcg", "preconditioned conjugate gradients (symmetric positive definite: pressure)", Pcg::parameters()};
}  // namespace

}  // namespace numels::linear
