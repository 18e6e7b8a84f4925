#include "algorithm/OldFluxCorrection.hpp"

#include "mesh/PolyMesh.hpp"
#include "parallel/ThreadReduce.hpp"

#include <algorithm>

namespace numels::algorithm {

OldFluxCorrection::OldFluxCorrection(const mesh::PolyMesh& mesh, double theta)
    : mesh_(mesh), theta_(theta), halo_(mesh) {
    departure_.assign(mesh.nInternalFaces(), 0.0);
    projectionDeparture_.assign(mesh.nInternalFaces(), 0.0);
    rate_.assign(mesh.nCells(), 0.0);
}

void OldFluxCorrection::beginStep(std::span<const double> flux, std::span<const Vec3> U,
                                  std::span<const double> projectionDeparture) {
    const auto& g = mesh_.geometry();
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    parallel::forEach(mesh_.nInternalFaces(), [&](Index f) {
        departure_[f] = flux[f] - (g.w[f] * U[own[f]] + (1.0 - g.w[f]) * U[nei[f]]).dot(g.Sf[f]);
        projectionDeparture_[f] = projectionDeparture[f];
    });
}

void OldFluxCorrection::carried(std::span<const double> implicitRate, double deltaT, std::span<double> carried) {
    // The rate of a ghost cell is its owner's: a ghost's own matrix row misses faces.
    std::copy(implicitRate.begin(), implicitRate.end(), rate_.begin());
    halo_.update(rate_);
    const auto& w = mesh_.geometry().w;
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    const double bHalf = 1.0 - 0.5 / (1.0 - 0.5 * (1.0 - theta_));  // b at x = 1/2
    parallel::forEach(mesh_.nInternalFaces(), [&](Index f) {
        const double x = std::max(0.0, deltaT * (w[f] * rate_[own[f]] + (1.0 - w[f]) * rate_[nei[f]]));
        const double b = x <= 0.5 ? 1.0 - (1.0 - x) / (1.0 - (1.0 - theta_) * x) : x <= 1.0 ? 2.0 * bHalf * (1.0 - x) : 0.0;
        const double c = std::max(0.0, 1.0 - x * (1.0 - b));
        carried[f] = c * departure_[f] - b * projectionDeparture_[f];
    });
    std::fill(carried.begin() + mesh_.nInternalFaces(), carried.end(), 0.0);
}

}  // namespace numels::algorithm
