#include "BiCgStab.hpp"

#include "linear/VectorOps.hpp"
#include "parallel/Threads.hpp"
#include "registry/Registrar.hpp"

#include <cmath>

namespace numels::linear {

BiCgStab::BiCgStab(const LinearSolverContext& context, const Dict& dict)
    : LinearSolver(context), control_(dict), preconditionerName_(dict.get<std::string>("preconditioner")),
      preconditioner_(Preconditioner::make(preconditionerName_)) {}

ParamSpec BiCgStab::parameters() {
    ParamSpec spec = IterationControl::parameters();
    spec.choice("preconditioner", {"DILU", "ILU0", "diagonal"}, "ILU0",
                "ILU0: incomplete LU without fill-in; DILU: OpenFOAM's diagonal incomplete LU; diagonal: Jacobi");
    return spec;
}

void BiCgStab::resize(std::size_t n) {
    for (auto* v : {&r_, &r0_, &p_, &y_, &Ay_, &s_, &z_, &t_}) v->resize(n);
}

SolveStats BiCgStab::solve(const CsrMatrix& A, std::span<const double> b, std::span<double> x) {
    checkSizes(A, b, x);
    resize(b.size());
    rows_.prepare(A);
    const std::size_t m = rows_.size();  // the rows solved here: all of them but on a distributed run
    const parallel::Communicator& comm = rows_.communicator();
    const auto owned = [this](std::vector<double>& v) { return rows_.owned(std::span<double>(v)); };

    SolveStats stats;
    rows_.exchange(x);
    A.multiply(x, y_);
    const double normFactor = A.normFactor(b, x, y_);
    parallel::forEach(static_cast<Index>(m), [&](Index i) { r_[i] = b[i] - y_[i]; });
    stats.initialResidual = rows_.sumMag(r_) / normFactor;
    stats.finalResidual = stats.initialResidual;
    checkFinite("bicgstab", stats.initialResidual);
    if (!control_.carryOn(0, stats.initialResidual, stats.finalResidual)) {
        stats.converged = control_.converged(stats.initialResidual, stats.finalResidual);
        return stats;
    }
    const Index row = preconditioner_->update(block_.of(A));
    if (comm.any(row >= 0))
        fail("bicgstab", "zero or non-finite pivot in row " + std::to_string(static_cast<long>(comm.max(1.0 * row))) +
                             " of the " + preconditionerName_ + " preconditioner");

    const auto breakdown = [this, &stats](const char* what) {
        fail("bicgstab", std::string(what) + " = 0 at iteration " + std::to_string(stats.iterations + 1) +
                             " (breakdown; try another preconditioner)");
    };
    r0_ = r_;
    double rho = 0.0, alpha = 0.0, omega = 0.0;
    do {
        const double rhoOld = rho;
        rho = rows_.dot(r0_, r_);
        if (rho == 0.0) breakdown("r0.r");
        if (stats.iterations == 0) {
            p_ = r_;
        } else {
            if (omega == 0.0) breakdown("omega");
            const double beta = (rho / rhoOld) * (alpha / omega);
            parallel::forEach(static_cast<Index>(m), [&](Index i) { p_[i] = r_[i] + beta * (p_[i] - omega * Ay_[i]); });
        }
        preconditioner_->apply(owned(p_), owned(y_));
        rows_.exchange(y_);
        A.multiply(y_, Ay_);
        const double r0Ay = rows_.dot(r0_, Ay_);
        if (r0Ay == 0.0) breakdown("r0.Ay");
        alpha = rho / r0Ay;
        parallel::forEach(static_cast<Index>(m), [&](Index i) { s_[i] = r_[i] - alpha * Ay_[i]; });
        stats.finalResidual = rows_.sumMag(s_) / normFactor;
        checkFinite("bicgstab", stats.finalResidual);
        // Half-step convergence: x + alpha y already solves it.
        if (control_.converged(stats.initialResidual, stats.finalResidual) &&
            stats.iterations + 1 >= control_.minIter()) {
            parallel::forEach(static_cast<Index>(m), [&](Index i) { x[i] += alpha * y_[i]; });
            ++stats.iterations;
            break;
        }
        preconditioner_->apply(owned(s_), owned(z_));
        rows_.exchange(z_);
        A.multiply(z_, t_);
        const double tt = rows_.dot(t_, t_);
        // t = 0 with s != 0 would need A z = 0 for z = M^-1 s != 0: singular.
        if (tt == 0.0) breakdown("t.t");
        omega = rows_.dot(t_, s_) / tt;
        parallel::forEach(static_cast<Index>(m), [&](Index i) {
            x[i] += alpha * y_[i] + omega * z_[i];
            r_[i] = s_[i] - omega * t_[i];
        });
        stats.finalResidual = rows_.sumMag(r_) / normFactor;
        checkFinite("bicgstab", stats.finalResidual);
    } while (control_.carryOn(++stats.iterations, stats.initialResidual, stats.finalResidual));
    rows_.exchange(x);
    stats.converged = control_.converged(stats.initialResidual, stats.finalResidual);
    return stats;
}

namespace {
const registry::Registrar<LinearSolver, BiCgStab> registerBiCgStab{
    "bicgstab", "van der Vorst's stabilised bi-conjugate gradients (non-symmetric: momentum, transport)",
    BiCgStab::parameters()};
}  // namespace

}  // namespace numels::linear
