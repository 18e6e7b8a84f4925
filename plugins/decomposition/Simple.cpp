#include "Simple.hpp"

#include "InputError.hpp"
#include "mesh/PolyMesh.hpp"
#include "registry/Registrar.hpp"

#include <algorithm>
#include <numeric>

namespace numels::parallel {

namespace {

// Directions that a 2-D mesh does not solve (its empty patches' normal).
std::array<bool, 3> emptyDirections(const mesh::PolyMesh& mesh) {
    std::array<bool, 3> empty{false, false, false};
    for (const auto& p : mesh.patches()) {
        if (p.type != mesh::PatchType::empty || p.size == 0) continue;
        const Vec3 n = mesh.geometry().Sf[p.start].cwiseAbs();
        Index k = 0;
        n.maxCoeff(&k);
        empty[static_cast<std::size_t>(k)] = true;
    }
    return empty;
}

// Cells [first, last) of `order` split into `parts` runs of (nearly) equal count.
Index runStart(Index first, Index last, int part, int parts) {
    return first + static_cast<Index>((static_cast<std::int64_t>(last - first) * part) / parts);
}

}  // namespace

Simple::Simple(const DecompositionContext&, const Dict& dict) : where_(dict.path()) {
    if (dict.has("n")) {
        const auto n = dict.get<std::vector<int>>("n");
        if (n.size() != 3 || std::any_of(n.begin(), n.end(), [](int v) { return v < 1; }))
            dict.sub("n").fail("expected three slab counts >= 1, e.g. [2, 1, 1]");
        n_ = {n[0], n[1], n[2]};
    }
}

ParamSpec Simple::parameters() {
    ParamSpec spec;
    spec.optional("n", ParamType::integerList, "", "slabs in x, y and z (their product = ranks); default: from the extents");
    return spec;
}

std::array<int, 3> Simple::counts(const mesh::PolyMesh& mesh, int nParts) const {
    if (n_[0] > 0) {
        if (n_[0] * n_[1] * n_[2] != nParts)
            throw InputError(where_ + ".n: " + std::to_string(n_[0]) + " x " + std::to_string(n_[1]) + " x " +
                             std::to_string(n_[2]) + " slabs for " + std::to_string(nParts) +
                             " ranks; their product must be the number of ranks");
        return n_;
    }
    // Each prime factor of nParts, largest first, cuts the direction whose
    // slabs are currently longest.
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (const Vec3& p : mesh.points()) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const auto empty = emptyDirections(mesh);
    std::vector<int> factors;
    for (int m = nParts, f = 2; m > 1;) {
        if (m % f == 0) {
            factors.push_back(f);
            m /= f;
        } else
            ++f;
    }
    std::sort(factors.rbegin(), factors.rend());
    std::array<int, 3> n{1, 1, 1};
    for (const int f : factors) {
        int best = -1;
        double longest = -1.0;
        for (int k = 0; k < 3; ++k) {
            const double length = (hi[k] - lo[k]) / n[static_cast<std::size_t>(k)];
            if (!empty[static_cast<std::size_t>(k)] && length > longest) longest = length, best = k;
        }
        n[static_cast<std::size_t>(best)] *= f;
    }
    return n;
}

std::vector<int> Simple::partition(const mesh::PolyMesh& mesh, int nParts) const {
    const auto n = counts(mesh, nParts);
    const auto& C = mesh.geometry().C;
    std::vector<Index> order(static_cast<std::size_t>(mesh.nCells()));
    std::iota(order.begin(), order.end(), Index{0});
    std::vector<int> rank(order.size(), 0);
    // Sort a run by one coordinate (ties by cell number, so every rank agrees).
    auto sortBy = [&](Index first, Index last, int k) {
        std::stable_sort(order.begin() + first, order.begin() + last,
                         [&](Index a, Index b) { return C[a][k] < C[b][k]; });
    };
    sortBy(0, mesh.nCells(), 0);
    for (int i = 0; i < n[0]; ++i) {
        const Index x0 = runStart(0, mesh.nCells(), i, n[0]), x1 = runStart(0, mesh.nCells(), i + 1, n[0]);
        sortBy(x0, x1, 1);
        for (int j = 0; j < n[1]; ++j) {
            const Index y0 = runStart(x0, x1, j, n[1]), y1 = runStart(x0, x1, j + 1, n[1]);
            sortBy(y0, y1, 2);
            for (int k = 0; k < n[2]; ++k) {
                const Index z0 = runStart(y0, y1, k, n[2]), z1 = runStart(y0, y1, k + 1, n[2]);
                for (Index c = z0; c < z1; ++c) rank[order[c]] = (i * n[1] + j) * n[2] + k;
            }
        }
    }
    return rank;
}

namespace {
const registry::Registrar<Decomposition, Simple> registerSimple{
    "simple", "slabs along x, y and z of equal cell count", Simple::parameters()};
}

}  // namespace numels::parallel
