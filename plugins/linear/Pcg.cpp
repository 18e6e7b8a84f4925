#include "Pcg.hpp"

#include "AmgPreconditioner.hpp"
#include "InputError.hpp"
#include "linear/VectorOps.hpp"
#include "parallel/Threads.hpp"
#include "registry/Registrar.hpp"

#include <cmath>
#include <stdexcept>

namespace numels::linear {

namespace {

std::unique_ptr<Preconditioner> makePreconditioner(const std::string& name, const Dict& dict) {
    const Dict amg = dict.sub("amg");
    if (name == "AMG")
        return std::make_unique<AmgPreconditioner>(
            AmgSettings(amg.validated(AmgSettings::parameters(), "AMG preconditioner")));
    if (!amg.json().empty())
        dict.fail("BoomerAMG settings are only read with \"preconditioner\": \"AMG\" (the preconditioner is \"" +
                      name + "\")",
                  "amg");
    return Preconditioner::make(name);
}

}  // namespace

Pcg::Pcg(const LinearSolverContext& context, const Dict& dict)
    : LinearSolver(context), control_(dict), preconditionerName_(dict.get<std::string>("preconditioner")),
      preconditioner_(makePreconditioner(preconditionerName_, dict)) {}

ParamSpec Pcg::parameters() {
    ParamSpec spec = IterationControl::parameters();
    spec.choice("preconditioner", {"DIC", "diagonal", "AMG"}, "DIC",
                "DIC: diagonal incomplete Cholesky (OpenFOAM's); diagonal: Jacobi; AMG: one hypre BoomerAMG V-cycle")
        .optional("amg", ParamType::object, nlohmann::json::object(), "",
                  "BoomerAMG keys for preconditioner AMG (those of `numels list linearSolver amg` but the tolerances)");
    return spec;
}

SolveStats Pcg::solve(const CsrMatrix& A, std::span<const double> b, std::span<double> x) {
    checkSizes(A, b, x);
    const std::size_t n = b.size();
    r_.resize(n);
    w_.resize(n);
    p_.resize(n);
    rows_.prepare(A);
    const std::size_t m = rows_.size();  // the rows solved here: all of them but on a distributed run
    const parallel::Communicator& comm = rows_.communicator();

    SolveStats stats;
    rows_.exchange(x);
    A.multiply(x, w_);
    const double normFactor = A.normFactor(b, x, w_);
    parallel::forEach(static_cast<Index>(m), [&](Index i) { r_[i] = b[i] - w_[i]; });
    stats.initialResidual = rows_.sumMag(r_) / normFactor;
    stats.finalResidual = stats.initialResidual;
    checkFinite("pcg", stats.initialResidual);

    try {
        if (control_.carryOn(0, stats.initialResidual, stats.finalResidual)) {
            const Index row = preconditioner_->update(preconditioner_->distributed() ? A : block_.of(A));
            if (comm.any(row >= 0)) {
                const std::string at = std::to_string(static_cast<long>(comm.max(1.0 * row)));
                if (preconditionerName_ == "AMG")
                    fail("pcg", "the diagonal of row " + at +
                                    " is not positive: BoomerAMG (the AMG preconditioner) needs a positive diagonal (is the "
                                    "matrix positive definite?)");
                fail("pcg", "zero or non-finite pivot in row " + at + " of the " + preconditionerName_ +
                                " preconditioner (is the matrix positive definite?)");
            }
            double wr = 0.0;
            do {
                const double wrOld = wr;
                preconditioner_->apply(rows_.owned(std::span<const double>(r_)), rows_.owned(std::span<double>(w_)));
                wr = rows_.dot(w_, r_);
                if (stats.iterations == 0) {
                    parallel::forEach(static_cast<Index>(m), [&](Index i) { p_[i] = w_[i]; });
                } else {
                    const double beta = wr / wrOld;
                    parallel::forEach(static_cast<Index>(m), [&](Index i) { p_[i] = w_[i] + beta * p_[i]; });
                }
                rows_.exchange(p_);
                A.multiply(p_, w_);
                const double wp = rows_.dot(w_, p_);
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
                parallel::forEach(static_cast<Index>(m), [&](Index i) {
                    x[i] += alpha * p_[i];
                    r_[i] -= alpha * w_[i];
                });
                stats.finalResidual = rows_.sumMag(r_) / normFactor;
                checkFinite("pcg", stats.finalResidual);
            } while (control_.carryOn(++stats.iterations, stats.initialResidual, stats.finalResidual));
            preconditioner_->solved(stats.iterations);
        }
    } catch (const RunError&) {
        throw;
    } catch (const std::runtime_error& e) {  // hypre's set-up or cycle (AMG)
        fail("pcg", std::string(e.what()) + " (the " + preconditionerName_ + " preconditioner)");
    }
    rows_.exchange(x);
    stats.converged = control_.converged(stats.initialResidual, stats.finalResidual);
    return stats;
}

namespace {
const registry::Registrar<LinearSolver, Pcg> registerPcg{
    "pcg", "preconditioned conjugate gradients (symmetric positive definite: pressure)", Pcg::parameters()};
}  // namespace

}  // namespace numels::linear
