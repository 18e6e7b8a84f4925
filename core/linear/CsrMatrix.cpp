#include "linear/CsrMatrix.hpp"

#include "fvm/LduSystem.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/Threads.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace numels::linear {

namespace {
// One counter for patterns and values of every matrix: an id never repeats,
// so a solver that cached a factorisation of another matrix cannot be fooled.
std::uint64_t nextId() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}
}  // namespace

CsrMatrix::CsrMatrix(const mesh::PolyMesh& mesh) { build(mesh); }

void CsrMatrix::build(const mesh::PolyMesh& mesh) {
    const std::span<const Index> owner(mesh.owner().data(), static_cast<std::size_t>(mesh.nInternalFaces()));
    build(mesh.nCells(), owner, mesh.neighbour());
    mesh_ = &mesh;
    nOwnedRows_ = mesh.nOwnedCells();
}

const parallel::MeshPartition* CsrMatrix::partition() const { return mesh_ ? mesh_->partition() : nullptr; }

const parallel::Communicator& CsrMatrix::communicator() const {
    return mesh_ ? mesh_->communicator() : parallel::serial();
}

void CsrMatrix::build(Index nCells, std::span<const Index> owner, std::span<const Index> neighbour) {
    if (nCells < 0 || owner.size() != neighbour.size())
        throw std::invalid_argument("CsrMatrix: " + std::to_string(owner.size()) + " owners for " +
                                    std::to_string(neighbour.size()) + " neighbours");
    const Index nF = static_cast<Index>(owner.size());
    for (Index f = 0; f < nF; ++f) {
        const Index o = owner[f], n = neighbour[f];
        if (o < 0 || n < 0 || o >= nCells || n >= nCells || o == n)
            throw std::invalid_argument("CsrMatrix: face " + std::to_string(f) + " joins cells " + std::to_string(o) +
                                        " and " + std::to_string(n) + " of " + std::to_string(nCells));
    }

    // Candidate columns per row (diagonal + every face), then sorted and
    // merged: a face list need not be ordered, and two faces may join the
    // same two cells. Done once per mesh, so clarity beats speed here.
    std::vector<Index> count(static_cast<std::size_t>(nCells), 1);
    for (Index f = 0; f < nF; ++f) {
        ++count[owner[f]];
        ++count[neighbour[f]];
    }
    std::vector<Index> start(static_cast<std::size_t>(nCells) + 1, 0);
    for (Index c = 0; c < nCells; ++c) start[c + 1] = start[c] + count[c];
    std::vector<Index> candidate(static_cast<std::size_t>(start[nCells]));
    std::vector<Index> next(start.begin(), start.end() - 1);
    for (Index c = 0; c < nCells; ++c) candidate[next[c]++] = c;
    for (Index f = 0; f < nF; ++f) {
        candidate[next[owner[f]]++] = neighbour[f];
        candidate[next[neighbour[f]]++] = owner[f];
    }

    nRows_ = nCells;
    nOwnedRows_ = nCells;
    mesh_ = nullptr;
    rowStart_.assign(static_cast<std::size_t>(nCells) + 1, 0);
    columns_.clear();
    columns_.reserve(candidate.size());
    for (Index c = 0; c < nCells; ++c) {
        const auto first = candidate.begin() + start[c], last = candidate.begin() + start[c + 1];
        std::sort(first, last);
        const auto end = std::unique(first, last);
        columns_.insert(columns_.end(), first, end);
        rowStart_[c + 1] = static_cast<Index>(columns_.size());
    }
    columns_.shrink_to_fit();
    values_.assign(columns_.size(), 0.0);

    const auto slotOf = [this](Index row, Index column) {
        const auto first = columns_.begin() + rowStart_[row], last = columns_.begin() + rowStart_[row + 1];
        return static_cast<Index>(std::lower_bound(first, last, column) - columns_.begin());
    };
    diagSlot_.resize(static_cast<std::size_t>(nCells));
    for (Index c = 0; c < nCells; ++c) diagSlot_[c] = slotOf(c, c);
    upperSlot_.resize(static_cast<std::size_t>(nF));
    lowerSlot_.resize(static_cast<std::size_t>(nF));
    for (Index f = 0; f < nF; ++f) {
        upperSlot_[f] = slotOf(owner[f], neighbour[f]);
        lowerSlot_[f] = slotOf(neighbour[f], owner[f]);
    }
    patternId_ = nextId();
    valuesId_ = nextId();
}

void CsrMatrix::fill(const fvm::LduSystem& eq) {
    if (static_cast<Index>(eq.diag.size()) != nRows_ || static_cast<Index>(eq.upper.size()) != nFaces() ||
        static_cast<Index>(eq.lower.size()) != nFaces())
        throw std::invalid_argument("CsrMatrix::fill: the equation has " + std::to_string(eq.diag.size()) +
                                    " cells and " + std::to_string(eq.upper.size()) + "/" +
                                    std::to_string(eq.lower.size()) + " faces, the pattern " +
                                    std::to_string(nRows_) + " and " + std::to_string(nFaces()));
    // Zero, then add: faces sharing a slot sum their coefficients.
    previous_.resize(values_.size());
    std::copy(values_.begin(), values_.end(), previous_.begin());
    std::fill(values_.begin(), values_.end(), 0.0);
    for (Index c = 0; c < nRows_; ++c) values_[diagSlot_[c]] += eq.diag[c];
    for (Index f = 0; f < nFaces(); ++f) {
        values_[upperSlot_[f]] += eq.upper[f];
        values_[lowerSlot_[f]] += eq.lower[f];
    }
    // Unchanged values keep their id, so a direct solver keeps its factorisation
    // (the pressure matrix changes only with the time step and the density).
    if (values_ != previous_) valuesId_ = nextId();
}

std::span<double> CsrMatrix::editValues() {
    valuesId_ = nextId();
    return values_;
}

void CsrMatrix::checkSizes(std::span<const double> x, std::span<const double> y) const {
    if (static_cast<Index>(x.size()) != nRows_ || static_cast<Index>(y.size()) != nRows_)
        throw std::invalid_argument("CsrMatrix: vectors of size " + std::to_string(x.size()) + " and " +
                                    std::to_string(y.size()) + " for " + std::to_string(nRows_) + " rows");
}

void CsrMatrix::multiply(std::span<const double> x, std::span<double> y) const {
    checkSizes(x, y);
    parallel::forEach(nOwnedRows_, [&](Index r) {
        double sum = 0.0;
        for (Index k = rowStart_[r]; k < rowStart_[r + 1]; ++k) sum += values_[k] * x[columns_[k]];
        y[r] = sum;
    });
}

void CsrMatrix::residual(std::span<const double> b, std::span<const double> x, std::span<double> r) const {
    checkSizes(b, x);
    checkSizes(x, r);
    for (Index i = 0; i < nOwnedRows_; ++i) {
        double sum = b[i];
        for (Index k = rowStart_[i]; k < rowStart_[i + 1]; ++k) sum -= values_[k] * x[columns_[k]];
        r[i] = sum;
    }
}

double CsrMatrix::normFactor(std::span<const double> b, std::span<const double> x, std::span<const double> Ax) const {
    checkSizes(b, x);
    checkSizes(x, Ax);
    const auto& comm = communicator();
    const double cells = comm.sum(static_cast<double>(nOwnedRows_));
    const double xRef = cells > 0 ? comm.sum(std::accumulate(x.begin(), x.begin() + nOwnedRows_, 0.0)) / cells : 0.0;
    double sum = 0.0;
    for (Index r = 0; r < nOwnedRows_; ++r) {
        double rowSum = 0.0;
        for (Index k = rowStart_[r]; k < rowStart_[r + 1]; ++k) rowSum += values_[k];
        const double AxRef = rowSum * xRef;
        sum += std::abs(Ax[r] - AxRef) + std::abs(b[r] - AxRef);
    }
    return comm.sum(sum) + 1e-20;  // OpenFOAM's solverPerformance::small_
}

bool CsrMatrix::symmetric(double relTol) const {
    for (Index f = 0; f < nFaces(); ++f) {
        const double u = values_[upperSlot_[f]], l = values_[lowerSlot_[f]];
        if (std::abs(u - l) > relTol * (std::abs(u) + std::abs(l))) return false;
    }
    return true;
}

}  // namespace numels::linear
