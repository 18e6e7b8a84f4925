#include "fvm/FluxSums.hpp"

#include "fvm/CellGather.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/MeshReduce.hpp"

#include <algorithm>
#include <cmath>

namespace numels::fvm {

void netOutflow(const mesh::PolyMesh& mesh, std::span<const double> flux, std::span<double> div) {
    std::fill(div.begin(), div.begin() + mesh.nCells(), 0.0);
    const auto F = [&](Index f) { return flux[f]; };
    gatherFaces<FaceSign::outward>(mesh, div, F, F);
}

void cellCourant(const mesh::PolyMesh& mesh, std::span<const double> flux, double deltaT, std::span<double> courant) {
    const auto& V = mesh.geometry().V;
    std::fill(courant.begin(), courant.begin() + mesh.nCells(), 0.0);
    const auto magF = [&](Index f) { return std::abs(flux[f]); };
    gatherFaces<FaceSign::same>(mesh, courant, magF, magF);
    parallel::forEach(mesh.nCells(), [&](Index c) { courant[c] *= 0.5 * deltaT / V[c]; });
}

double maxCourant(const mesh::PolyMesh& mesh, std::span<const double> flux, double deltaT, std::span<double> work) {
    cellCourant(mesh, flux, deltaT, work);
    return parallel::maxOverCells(mesh, [&](Index c) { return work[c]; });
}

}  // namespace numels::fvm
