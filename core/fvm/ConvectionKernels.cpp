#include "fvm/ConvectionKernels.hpp"

#include "fvm/CellGather.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Threads.hpp"

#include <algorithm>
#include <cmath>

namespace numels::fvm {

void convectiveDivergence(const mesh::PolyMesh& mesh, std::span<const double> flux, std::span<const double> phi,
                          std::span<const double> beta, std::span<const double> inflowValues, std::span<double> div) {
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const Index nInternal = mesh.nInternalFaces();
    std::fill(div.begin(), div.begin() + mesh.nCells(), 0.0);
    gatherFaces<FaceSign::outward>(mesh, div,
        [&](Index f) {
            const double F = flux[f];
            const Index donor = F >= 0 ? own[f] : nei[f];
            const Index acceptor = F >= 0 ? nei[f] : own[f];
            return F * (phi[donor] + beta[f] * (phi[acceptor] - phi[donor]));
        },
        [&](Index f) {
            const double F = flux[f];
            return F * (F >= 0 ? phi[own[f]] : inflowValues[f - nInternal]);
        });
}

void convectiveFaceFlux(const mesh::PolyMesh& mesh, std::span<const double> flux, std::span<const double> phi,
                        std::span<const double> beta, std::span<const double> inflowValues,
                        std::span<double> faceFlux) {
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const Index nInternal = mesh.nInternalFaces();
    parallel::forEach(mesh.nFaces(), [&](Index f) {
        const double F = flux[f];
        if (f >= nInternal) {
            faceFlux[f] = F * (F >= 0 ? phi[own[f]] : inflowValues[f - nInternal]);
            return;
        }
        const Index donor = F >= 0 ? own[f] : nei[f];
        const Index acceptor = F >= 0 ? nei[f] : own[f];
        faceFlux[f] = F * (phi[donor] + beta[f] * (phi[acceptor] - phi[donor]));
    });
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
    // A distributed run relaxes its owned rows; ghost columns are read, never relaxed.
    nRelaxed_ = mesh.nOwnedCells();
    colourChunks(nRelaxed_);
}

void ConvectionOperator::colourChunks(Index nCells) {
    // Greedy colouring of the chunk graph in chunk order: chunks of one colour
    // share no matrix entry, so they can be relaxed at the same time.
    const Index nChunks = (nCells + sweepChunk - 1) / sweepChunk;
    std::vector<int> colour(nChunks, -1);
    std::vector<char> taken;
    int nColours = 0;
    for (Index a = 0; a < nChunks; ++a) {
        taken.assign(nColours + 1, 0);
        for (Index c = a * sweepChunk; c < std::min(nCells, (a + 1) * sweepChunk); ++c)
            for (Index k = start_[c]; k < start_[c + 1]; ++k) {
                const Index b = column_[k] / sweepChunk;
                if (b != a && b < nChunks && colour[b] >= 0) taken[colour[b]] = 1;
            }
        colour[a] = static_cast<int>(std::find(taken.begin(), taken.end(), 0) - taken.begin());
        nColours = std::max(nColours, colour[a] + 1);
    }
    colourStart_.assign(nColours + 1, 0);
    for (Index a = 0; a < nChunks; ++a) ++colourStart_[colour[a] + 1];
    for (int k = 0; k < nColours; ++k) colourStart_[k + 1] += colourStart_[k];
    chunks_.resize(nChunks);
    std::vector<Index> fill(colourStart_.begin(), colourStart_.end() - 1);
    for (Index a = 0; a < nChunks; ++a) chunks_[fill[colour[a]]++] = a;
}

void ConvectionOperator::build(const mesh::PolyMesh& mesh, std::span<const double> flux, std::span<const double> beta,
                               double deltaT, double theta) {
    const auto& V = mesh.geometry().V;
    const Index nInternal = mesh.nInternalFaces();
    // F alpha_f with alpha_f = (1 - beta) alpha_C + beta alpha_D: +F alpha_f in the owner's
    // row, -F alpha_f in the neighbour's.
    const auto toOwner = [&](Index f) {
        return theta * flux[f] * (flux[f] >= 0 ? 1.0 - beta[f] : beta[f]);
    };
    const auto toNeighbour = [&](Index f) {
        return theta * flux[f] * (flux[f] >= 0 ? beta[f] : 1.0 - beta[f]);
    };
    parallel::forEach(mesh.nCells(), [&](Index c) { diag_[c] = V[c] / deltaT; });
    if (parallel::runsSerially(mesh.nCells())) {
        // One pass over the faces; the same sums as the gather below.
        const auto& own = mesh.owner();
        const auto& nei = mesh.neighbour();
        for (Index f = 0; f < nInternal; ++f) {
            const double o = toOwner(f), n = toNeighbour(f);
            diag_[own[f]] += o;
            coeff_[ownerSlot_[f]] = n;
            diag_[nei[f]] -= n;
            coeff_[neighbourSlot_[f]] = -o;
        }
        for (Index f = nInternal; f < mesh.nFaces(); ++f)
            if (flux[f] > 0) diag_[own[f]] += theta * flux[f];
        return;
    }
    parallel::forEach(nInternal, [&](Index f) {
        coeff_[ownerSlot_[f]] = toNeighbour(f);
        coeff_[neighbourSlot_[f]] = -toOwner(f);
    });
    gatherFacesBySide(
        mesh, std::span<double>(diag_), [&](Index f, bool owner) { return owner ? toOwner(f) : -toNeighbour(f); },
        [&](Index f) { return flux[f] > 0 ? theta * flux[f] : 0.0; });
}

void ConvectionOperator::sweep(std::span<const double> rhs, std::span<double> x, int sweeps) const {
    const Index n = nRelaxed_;
    const int nColours = static_cast<int>(colourStart_.size()) - 1;
    auto relax = [&](Index c) {
        double s = rhs[c];
        for (Index k = start_[c]; k < start_[c + 1]; ++k) s -= coeff_[k] * x[column_[k]];
        x[c] = s / diag_[c];
    };
    // Forward: colours up, each chunk's cells up; backward: colours down, cells
    // down. One chunk (a mesh of at most sweepChunk cells) is the plain
    // lexicographic symmetric Gauss-Seidel.
    const int threads = parallel::threadCount();
#pragma omp parallel num_threads(threads) if (!parallel::runsSerially(n) && chunks_.size() > 1)
    for (int s = 0; s < sweeps; ++s) {
        for (int colour = 0; colour < nColours; ++colour) {
#pragma omp for schedule(static)
            for (Index i = colourStart_[colour]; i < colourStart_[colour + 1]; ++i) {
                const Index end = std::min(n, (chunks_[i] + 1) * sweepChunk);
                for (Index c = chunks_[i] * sweepChunk; c < end; ++c) relax(c);
            }
        }
        for (int colour = nColours - 1; colour >= 0; --colour) {
#pragma omp for schedule(static)
            for (Index i = colourStart_[colour]; i < colourStart_[colour + 1]; ++i) {
                const Index begin = chunks_[i] * sweepChunk;
                for (Index c = std::min(n, begin + sweepChunk) - 1; c >= begin; --c) relax(c);
            }
        }
    }
}

}  // namespace numels::fvm
