#include "fvm/ConvectionKernels.hpp"

#include "mesh/PolyMesh.hpp"

#include <cmath>

namespace numels::fvm {

void convectiveDivergence(const mesh::PolyMesh& mesh, std::span<const double> flux, std::span<const double> phi,
                          std::span<const double> beta, std::span<const double> inflowValues, std::span<double> div) {
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const Index nInternal = mesh.nInternalFaces();
    for (Index c = 0; c < mesh.nCells(); ++c) div[c] = 0.0;
    for (Index f = 0; f < nInternal; ++f) {
        const double F = flux[f];
        const Index donor = F >= 0 ? own[f] : nei[f];
        const Index acceptor = F >= 0 ? nei[f] : own[f];
        const double phiF = phi[donor] + beta[f] * (phi[acceptor] - phi[donor]);
        div[own[f]] += F * phiF;
        div[nei[f]] -= F * phiF;
    }
    for (Index f = nInternal; f < mesh.nFaces(); ++f) {
        const double F = flux[f];
        div[own[f]] += F * (F >= 0 ? phi[own[f]] : inflowValues[f - nInternal]);
    }
}

void convectiveFaceFlux(const mesh::PolyMesh& mesh, std::span<const double> flux, std::span<const double> phi,
                        std::span<const double> beta, std::span<const double> inflowValues,
                        std::span<double> faceFlux) {
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const Index nInternal = mesh.nInternalFaces();
    for (Index f = 0; f < nInternal; ++f) {
        const double F = flux[f];
        const Index donor = F >= 0 ? own[f] : nei[f];
        const Index acceptor = F >= 0 ? nei[f] : own[f];
        faceFlux[f] = F * (phi[donor] + beta[f] * (phi[acceptor] - phi[donor]));
    }
    for (Index f = nInternal; f < mesh.nFaces(); ++f) {
        const double F = flux[f];
        faceFlux[f] = F * (F >= 0 ? phi[own[f]] : inflowValues[f - nInternal]);
    }
}

void ConvectionOperator::setPattern(const mesh::PolyMesh& mesh) {
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const Index nCells = mesh.nCells(), nInternal = mesh.nInternalFaces();
    start_.assign(nCells + 1, 0);
    for (Index f = 0; f < nInternal; ++f) {
        ++start_[own[f] + 1];
        ++start_[nei[f] + 1];
    }
    for (Index c = 0; c < nCells; ++c) start_[c + 1] += start_[c];
    column_.resize(start_.back());
    coeff_.assign(start_.back(), 0.0);
    ownerSlot_.resize(nInternal);
    neighbourSlot_.resize(nInternal);
    std::vector<Index> fill(start_.begin(), start_.end() - 1);
    for (Index f = 0; f < nInternal; ++f) {
        ownerSlot_[f] = fill[own[f]];
        column_[fill[own[f]]++] = nei[f];
        neighbourSlot_[f] = fill[nei[f]];
        column_[fill[nei[f]]++] = own[f];
    }
    diag_.assign(nCells, 0.0);
}

void ConvectionOperator::build(const mesh::PolyMesh& mesh, std::span<const double> flux, std::span<const double> beta,
                               double deltaT, double theta) {
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const auto& V = mesh.geometry().V;
    const Index nCells = mesh.nCells(), nInternal = mesh.nInternalFaces();
    for (Index c = 0; c < nCells; ++c) diag_[c] = V[c] / deltaT;
    for (Index f = 0; f < nInternal; ++f) {
        // F alpha_f with alpha_f = (1 - beta) alpha_C + beta alpha_D: +F alpha_f in the owner's
        // row, -F alpha_f in the neighbour's.
        const double F = theta * flux[f];
        const bool ownerDonor = flux[f] >= 0;
        const double toOwner = F * (ownerDonor ? 1.0 - beta[f] : beta[f]);
        const double toNeighbour = F * (ownerDonor ? beta[f] : 1.0 - beta[f]);
        diag_[own[f]] += toOwner;
        coeff_[ownerSlot_[f]] = toNeighbour;
        diag_[nei[f]] -= toNeighbour;
        coeff_[neighbourSlot_[f]] = -toOwner;
    }
    for (Index f = nInternal; f < mesh.nFaces(); ++f)
        if (flux[f] > 0) diag_[own[f]] += theta * flux[f];
}

void ConvectionOperator::sweep(std::span<const double> rhs, std::span<double> x, int sweeps) const {
    const Index n = static_cast<Index>(diag_.size());
    auto relax = [&](Index c) {
        double s = rhs[c];
        for (Index k = start_[c]; k < start_[c + 1]; ++k) s -= coeff_[k] * x[column_[k]];
        x[c] = s / diag_[c];
    };
    for (int s = 0; s < sweeps; ++s) {
        for (Index c = 0; c < n; ++c) relax(c);
        for (Index c = n - 1; c >= 0; --c) relax(c);
    }
}

}  // namespace numels::fvm
