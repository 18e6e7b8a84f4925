#include "algorithm/AlphaFluxLimiter.hpp"

#include "fvm/FluxSums.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"

#include <algorithm>
#include <cmath>

namespace numels::algorithm {

AlphaFluxLimiter::AlphaFluxLimiter(const mesh::PolyMesh& mesh)
    : mesh_(mesh), halo_(mesh), low_(mesh.nFaces()), div_(mesh.nCells()), alphaLow_(mesh.nCells()),
      inPlus_(mesh.nCells()), outMinus_(mesh.nCells()), rPlus_(mesh.nCells()), rMinus_(mesh.nCells()) {}

long AlphaFluxLimiter::limit(std::span<const double> alphaOld, std::span<const double> fluxOld,
                             std::span<const double> fluxNew, std::span<const double> inflowOld,
                             std::span<const double> inflowNew, double theta, double deltaT, double tolerance,
                             std::span<double> alphaFlux) {
    const auto& V = mesh_.geometry().V;
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    const Index nInternal = mesh_.nInternalFaces(), nFaces = mesh_.nFaces(), nCells = mesh_.nCells();
    const Index nOwned = mesh_.nOwnedCells();
    const auto& comm = mesh_.communicator();

    // In bounds already: nothing to do.
    fvm::netOutflow(mesh_, alphaFlux, div_);
    double excursion = 0;
    for (Index c = 0; c < nOwned; ++c) {
        const double a = alphaOld[c] - deltaT / V[c] * div_[c];
        excursion = std::max({excursion, -a, a - 1.0});
    }
    if (comm.max(excursion) <= tolerance) return 0;

    // The upwind flux of alpha^n, old and new flux weighted as the step is.
    auto upwind = [&](Index f, double F, std::span<const double> inflow) {
        if (F >= 0) return F * alphaOld[own[f]];
        return F * (f < nInternal ? alphaOld[nei[f]] : inflow[f - nInternal]);
    };
    for (Index f = 0; f < nFaces; ++f)
        low_[f] = theta * upwind(f, fluxNew[f], inflowNew) + (1 - theta) * upwind(f, fluxOld[f], inflowOld);
    fvm::netOutflow(mesh_, low_, div_);
    for (Index c = 0; c < nCells; ++c) alphaLow_[c] = alphaOld[c] - deltaT / V[c] * div_[c];

    // Each cell's antidiffusive inflow and outflow, and the room it has.
    std::fill(inPlus_.begin(), inPlus_.end(), 0.0);
    std::fill(outMinus_.begin(), outMinus_.end(), 0.0);
    for (Index f = 0; f < nFaces; ++f) {
        const double A = alphaFlux[f] - low_[f];  // leaves the owner
        if (A > 0) {
            outMinus_[own[f]] += A;
            if (f < nInternal) inPlus_[nei[f]] += A;
        } else {
            inPlus_[own[f]] -= A;
            if (f < nInternal) outMinus_[nei[f]] -= A;
        }
    }
    for (Index c = 0; c < nOwned; ++c) {
        const double up = std::max(0.0, 1.0 - alphaLow_[c]) * V[c] / deltaT;
        const double down = std::max(0.0, alphaLow_[c]) * V[c] / deltaT;
        rPlus_[c] = inPlus_[c] > up ? up / inPlus_[c] : 1.0;
        rMinus_[c] = outMinus_[c] > down ? down / outMinus_[c] : 1.0;
    }
    halo_.update(rPlus_);  // a face to a ghost takes the ghost owner's factors
    halo_.update(rMinus_);

    long changed = 0;
    for (Index f = 0; f < nFaces; ++f) {
        const double A = alphaFlux[f] - low_[f];
        double lambda;
        if (f < nInternal)
            lambda = A > 0 ? std::min(rMinus_[own[f]], rPlus_[nei[f]]) : std::min(rPlus_[own[f]], rMinus_[nei[f]]);
        else
            lambda = A > 0 ? rMinus_[own[f]] : rPlus_[own[f]];
        if (lambda < 1.0) {
            alphaFlux[f] = low_[f] + lambda * A;
            if (own[f] < nOwned) ++changed;
        }
    }
    return static_cast<long>(comm.sum(static_cast<double>(changed)));
}

}  // namespace numels::algorithm
