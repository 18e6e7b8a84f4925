#include "fvm/FluxSums.hpp"

#include "mesh/PolyMesh.hpp"

#include <algorithm>
#include <cmath>

namespace numels::fvm {

void netOutflow(const mesh::PolyMesh& mesh, std::span<const double> flux, std::span<double> div) {
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    std::fill(div.begin(), div.begin() + mesh.nCells(), 0.0);
    for (Index f = 0; f < mesh.nFaces(); ++f) {
        div[own[f]] += flux[f];
        if (f < mesh.nInternalFaces()) div[nei[f]] -= flux[f];
    }
}

void cellCourant(const mesh::PolyMesh& mesh, std::span<const double> flux, double deltaT, std::span<double> courant) {
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    std::fill(courant.begin(), courant.begin() + mesh.nCells(), 0.0);
    for (Index f = 0; f < mesh.nFaces(); ++f) {
        courant[own[f]] += std::abs(flux[f]);
        if (f < mesh.nInternalFaces()) courant[nei[f]] += std::abs(flux[f]);
    }
    for (Index c = 0; c < mesh.nCells(); ++c) courant[c] *= 0.5 * deltaT / mesh.geometry().V[c];
}

double maxCourant(const mesh::PolyMesh& mesh, std::span<const double> flux, double deltaT, std::span<double> work) {
    cellCourant(mesh, flux, deltaT, work);
    return *std::max_element(work.begin(), work.begin() + mesh.nCells());
}

}  // namespace numels::fvm
