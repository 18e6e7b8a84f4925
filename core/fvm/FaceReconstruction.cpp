#include "fvm/FaceReconstruction.hpp"

#include "fvm/CellGather.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Threads.hpp"

#include <Eigen/LU>

namespace numels::fvm {

FaceReconstruction::FaceReconstruction(const mesh::PolyMesh& mesh) : mesh_(mesh) {
    const auto& g = mesh.geometry();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const Index nInternal = mesh.nInternalFaces();
    std::vector<Mat3> sum(mesh.nCells(), Mat3::Zero());
    skip_.assign(mesh.nFaces() - nInternal, 0);
    for (Index f = 0; f < mesh.nFaces(); ++f) {
        const Mat3 t = g.Sf[f] * g.Sf[f].transpose() / g.magSf[f];
        sum[own[f]] += t;
        if (f < nInternal) sum[nei[f]] += t;
    }
    for (const auto& p : mesh.patches())
        if (p.type == mesh::PatchType::empty)
            for (Index f = p.start; f < p.start + p.size; ++f) skip_[f - nInternal] = 1;
    inverse_.resize(mesh.nCells());
    for (Index c = 0; c < mesh.nCells(); ++c) inverse_[c] = sum[c].inverse();
}

void FaceReconstruction::reconstruct(std::span<const double> faceFlux, std::span<Vec3> cellVector) const {
    const auto& g = mesh_.geometry();
    const Index nInternal = mesh_.nInternalFaces();
    std::fill(cellVector.begin(), cellVector.end(), Vec3::Zero());
    gatherFaces<FaceSign::same>(mesh_, cellVector, [&](Index f) -> Vec3 { return g.Sf[f] * (faceFlux[f] / g.magSf[f]); },
        [&](Index f) -> Vec3 {
            return skip_[f - nInternal] ? Vec3(Vec3::Zero()) : Vec3(g.Sf[f] * (faceFlux[f] / g.magSf[f]));
        });
    parallel::forEach(mesh_.nCells(), [&](Index c) { cellVector[c] = inverse_[c] * cellVector[c]; });
}

}  // namespace numels::fvm
