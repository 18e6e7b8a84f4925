#include "algorithm/AlphaEquation.hpp"

#include "InputError.hpp"
#include "dictionary/Suggest.hpp"
#include "fvm/ConvectionScheme.hpp"
#include "fvm/FluxSums.hpp"
#include "fvm/GaussGradient.hpp"
#include "fvm/VofScheme.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/MeshReduce.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace numels::algorithm {

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
}  // namespace

// alpha's scheme: a vof scheme, or else a (bounded) convection scheme.
std::unique_ptr<fvm::FaceInterpolation> makeAlphaScheme(const mesh::PolyMesh& mesh, const Dict& d) {
    const std::string name = registry::typeOf(d, "vof scheme");
    const auto& vof = registry::Registry<fvm::VofScheme>::instance();
    const auto& convection = registry::Registry<fvm::ConvectionScheme>::instance();
    if (vof.has(name)) return vof.create({mesh}, d);
    if (convection.has(name)) return convection.create({mesh}, d);
    std::vector<std::string> all = vof.names();
    for (const auto& n : convection.names()) all.push_back(n);
    const Dict where = d.isString() ? d : d.sub("type");
    where.fail("unknown scheme \"" + name + "\" for alpha;" + dictionary::didYouMean(name, all) + "\n  " +
               vof.validNamesLine() + "\n  " + convection.validNamesLine());
}

ParamSpec AlphaEquation::parameters(int weightUpdates) {
    ParamSpec s;
    s.optional("tolerance", ParamType::number, 1e-6, "",
               "implicit iterations stop when sum|residual| / sum(V/dt) falls below this")
        .optional("maxIterations", ParamType::integer, 50, "", "implicit iterations per step at most")
        .optional("sweeps", ParamType::integer, 2, "", "symmetric Gauss-Seidel sweeps per iteration")
        .optional("weightUpdates", ParamType::integer, weightUpdates, "",
                  "iterations that re-evaluate the scheme's weights; later ones keep them fixed")
        .optional("boundTolerance", ParamType::number, 3e-7, "",
                  "and no cell's alpha out of [0, 1] by more than this where the iterations still move it")
        .optional("limiter", ParamType::boolean, true, "",
                  "bound alpha to [0, 1] by limiting the part of each face flux beyond upwind where a step "
                  "would leave it (Zalesak's flux-corrected transport, as interFoam's MULES; AlphaFluxLimiter.hpp)")
        .optional("andersonHistory", ParamType::integer, 3, "",
                  "earlier corrections Anderson-mixed into each one (0: the plain iteration)")
        .choice("initialGuess", {"explicitStep", "oldTime"}, "explicitStep",
                "first iterate: the explicit step with the old weights, or alpha^n");
    return s;
}

AlphaEquation::AlphaEquation(fields::CellField<double>& alpha, std::unique_ptr<fvm::FaceInterpolation> scheme,
                             double theta, const Dict& settings)
    : alpha_(alpha), mesh_(alpha.mesh()), scheme_(std::move(scheme)), theta_(theta), halo_(alpha.mesh()),
      mixing_(settings.get<int>("andersonHistory"), alpha.mesh().nOwnedCells(), alpha.mesh().communicator()),
      fluxLimiter_(alpha.mesh()) {
    tolerance_ = settings.get<double>("tolerance");
    boundTolerance_ = settings.get<double>("boundTolerance");
    limiter_ = settings.get<bool>("limiter");
    maxIterations_ = settings.get<int>("maxIterations");
    sweeps_ = settings.get<int>("sweeps");
    weightUpdates_ = settings.get<int>("weightUpdates");
    if (weightUpdates_ < 1) settings.fail("expected at least 1 weight update", "weightUpdates");
    if (maxIterations_ < 1) settings.fail("expected at least 1 iteration", "maxIterations");
    const int history = settings.get<int>("andersonHistory");
    if (history < 0 || history > linear::AndersonMixing::maxDepth)
        settings.fail("expected 0 to " + std::to_string(linear::AndersonMixing::maxDepth) + " earlier corrections",
                      "andersonHistory");
    explicitGuess_ = settings.get<std::string>("initialGuess") == "explicitStep";

    const Index nF = mesh_.nFaces(), nB = nF - mesh_.nInternalFaces(), nC = mesh_.nCells();
    for (auto* v : {&alphaOld_, &divOld_, &divNew_, &residualCells_, &delta_, &alphaIter_, &lastStep_, &div_})
        v->assign(nC, 0.0);
    for (auto* v : {&faceFluxOld_, &alphaFlux_}) v->assign(nF, 0.0);
    for (auto* v : {&inflowOld_, &inflow_, &boundary_}) v->assign(nB, 0.0);
    beta_.assign(mesh_.nInternalFaces(), 0.0);
    grad_.assign(nC, Vec3::Zero());
    jacobian_.setPattern(mesh_);
}

void AlphaEquation::boundaryInflow(std::span<double> inflow) const {
    for (Index f = mesh_.nInternalFaces(); f < mesh_.nFaces(); ++f)
        inflow[f - mesh_.nInternalFaces()] = alpha_.boundaryFaceValue(f);
}

void AlphaEquation::faceWeights(std::span<const double> phi, std::span<const double> flux,
                                std::span<const double> inflow, double deltaT) {
    const auto t0 = Clock::now();
    // Boundary values for the gradient: the inflow value where flow enters, the cell value elsewhere.
    const Index nInternal = mesh_.nInternalFaces();
    parallel::forEach(mesh_.nFaces() - nInternal, [&](Index b) {
        boundary_[b] = flux[nInternal + b] < 0 ? inflow[b] : phi[mesh_.owner()[nInternal + b]];
    });
    fvm::gaussGradient(mesh_, phi, boundary_, grad_);
    scheme_->weights({mesh_, phi, grad_, flux, deltaT}, beta_);
    interpolationSeconds_ += seconds(t0, Clock::now());
}

void AlphaEquation::faceFraction(std::span<const double> flux, double deltaT, std::span<double> fraction) {
    boundaryInflow(inflow_);
    faceWeights(alpha_.values(), flux, inflow_, deltaT);
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    const Index nInternal = mesh_.nInternalFaces();
    parallel::forEach(nInternal, [&](Index f) {
        const bool forward = flux[f] >= 0.0;
        const double donor = alpha_[forward ? own[f] : nei[f]], acceptor = alpha_[forward ? nei[f] : own[f]];
        fraction[f] = donor + beta_[f] * (acceptor - donor);
    });
    for (Index f = nInternal; f < mesh_.nFaces(); ++f)
        fraction[f] = flux[f] < 0 ? inflow_[f - nInternal] : alpha_[own[f]];
}

void AlphaEquation::beginStep(std::span<const double> fluxOld, double deltaT) {
    std::copy(alpha_.values().begin(), alpha_.values().end(), alphaOld_.begin());
    fluxOld_.assign(fluxOld.begin(), fluxOld.end());
    boundaryInflow(inflowOld_);
    if (theta_ >= 1.0) {
        std::fill(faceFluxOld_.begin(), faceFluxOld_.end(), 0.0);
        std::fill(divOld_.begin(), divOld_.end(), 0.0);
        return;
    }
    faceWeights(alphaOld_, fluxOld, inflowOld_, deltaT);
    const auto t0 = Clock::now();
    fvm::convectiveFaceFlux(mesh_, fluxOld, alphaOld_, beta_, inflowOld_, faceFluxOld_);
    fvm::netOutflow(mesh_, faceFluxOld_, divOld_);
    updateSeconds_ += seconds(t0, Clock::now());
}

void AlphaEquation::initialIterate(double deltaT) {
    alphaIter_ = alphaOld_;
    std::fill(lastStep_.begin(), lastStep_.end(), 0.0);
    // Crank-Nicolson's explicit half is already summed: its step is a better
    // start than alpha^n by the change of the flux divergence over the step.
    // (Euler has no explicit half; it starts from alpha^n.)
    if (!explicitGuess_ || theta_ >= 1.0) return;
    const auto& V = mesh_.geometry().V;
    parallel::forEach(mesh_.nCells(), [&](Index c) {
        lastStep_[c] = -deltaT / V[c] * divOld_[c];
        alphaIter_[c] = alphaOld_[c] + lastStep_[c];
    });
    halo_.update(alphaIter_);  // the outer ghost layer's face sums are not its owner's
}

double AlphaEquation::unresolvedExcursion(double deltaT) const {
    // The step ends at alphaIter + residual dt / V (the flux form): where that
    // leaves [0, 1], the part of the excursion that the residual and the last
    // iteration still move is what more iterations can remove. The global sum
    // alone lets a few interface cells keep it (the mixing can step past the
    // bounds there); an excursion of the converged scheme itself (Gamma with
    // Crank-Nicolson) stands still and does not count.
    const auto& V = mesh_.geometry().V;
    return parallel::maxOverCells(mesh_, [&](Index c) {
        const double change = residualCells_[c] * deltaT / V[c];
        const double next = alphaIter_[c] + change;
        return std::min(std::abs(change) + std::abs(lastStep_[c]), std::max({0.0, -next, next - 1.0}));
    });
}

void AlphaEquation::solve(std::span<const double> fluxNew, double deltaT) {
    const auto& V = mesh_.geometry().V;
    const Index nC = mesh_.nCells(), nF = mesh_.nFaces();
    boundaryInflow(inflow_);
    iterations_ = 0;
    residual_ = 0;
    bool converged = theta_ == 0.0;
    if (theta_ > 0.0) {
        initialIterate(deltaT);
        mixing_.restart();
        const double scale = parallel::sumOverCells(mesh_, [&](Index c) { return V[c] / deltaT; });
        for (int k = 0;; ++k) {
            // The first iterations follow the weights; then they are frozen, so the
            // last iterations converge on a linear problem (the NVD switches
            // would otherwise keep the residual from falling).
            if (k < weightUpdates_) faceWeights(alphaIter_, fluxNew, inflow_, deltaT);
            // Frozen weights are another fixed-point map: mix no history across the switch.
            if (k == weightUpdates_) mixing_.restart();
            const auto t1 = Clock::now();
            fvm::convectiveDivergence(mesh_, fluxNew, alphaIter_, beta_, inflow_, divNew_);
            parallel::forEach(nC, [&](Index c) {
                residualCells_[c] = -(V[c] * (alphaIter_[c] - alphaOld_[c]) / deltaT + theta_ * divNew_[c] +
                                      (1.0 - theta_) * divOld_[c]);
            });
            residual_ = parallel::sumOverCells(mesh_, [&](Index c) { return std::abs(residualCells_[c]); }) / scale;
            if (k == 0) stats_.initialResidual = residual_;
            converged = residual_ < tolerance_ && unresolvedExcursion(deltaT) < boundTolerance_;
            if (converged || k == maxIterations_) {
                updateSeconds_ += seconds(t1, Clock::now());
                break;
            }
            // Newton-like correction with the weights of this iterate frozen.
            jacobian_.build(mesh_, fluxNew, beta_, deltaT, theta_);
            std::fill(delta_.begin(), delta_.end(), 0.0);
            jacobian_.sweep(residualCells_, delta_, sweeps_);
            const Index nOwned = mesh_.nOwnedCells();
            std::copy(alphaIter_.begin(), alphaIter_.begin() + nOwned, lastStep_.begin());
            mixing_.next(alphaIter_, delta_);
            parallel::forEach(nOwned, [&](Index c) { lastStep_[c] = alphaIter_[c] - lastStep_[c]; });
            halo_.update(alphaIter_);  // the sweep and the mixing wrote the owned cells only
            ++iterations_;
            updateSeconds_ += seconds(t1, Clock::now());
        }
    }

    stats_.iterations = iterations_;
    stats_.finalResidual = residual_;
    stats_.converged = converged;
    // The update in flux form with the face flux of alpha: conservative
    // whatever the iterations reached.
    const auto t2 = Clock::now();
    if (theta_ > 0.0) fvm::convectiveFaceFlux(mesh_, fluxNew, alphaIter_, beta_, inflow_, alphaFlux_);
    else std::fill(alphaFlux_.begin(), alphaFlux_.end(), 0.0);
    parallel::forEach(nF, [&](Index f) { alphaFlux_[f] = theta_ * alphaFlux_[f] + (1.0 - theta_) * faceFluxOld_[f]; });
    limitedFaces_ = limiter_ ? fluxLimiter_.limit(alphaOld_, fluxOld_, fluxNew, inflowOld_, inflow_, theta_, deltaT,
                                                  boundTolerance_, alphaFlux_)
                             : 0;
    fvm::netOutflow(mesh_, alphaFlux_, div_);
    parallel::forEach(nC, [&](Index c) { alpha_[c] = alphaOld_[c] - deltaT / V[c] * div_[c]; });
    halo_.update(alpha_.values());  // the outer ghost layer's face fluxes are not its owner's
    alpha_.correctBoundary();
    updateSeconds_ += seconds(t2, Clock::now());
}

}  // namespace numels::algorithm
