#include "fvm/GradientScheme.hpp"

#include "InputError.hpp"
#include "fields/CellField.hpp"
#include "mesh/PolyMesh.hpp"
#include "registry/RegistryImpl.hpp"

#include <stdexcept>

namespace numels::fvm {

GradientScheme::GradientScheme(const GradientContext& context) : mesh_(context.mesh) {}

void GradientScheme::gradientOf(const fields::CellField<double>& phi, std::span<Vec3> grad) const {
    // Per-thread scratch, sized on first use: a step allocates nothing, and
    // threads share nothing mutable.
    thread_local std::vector<double> boundary;
    boundary.resize(static_cast<std::size_t>(mesh_.nFaces() - mesh_.nInternalFaces()));
    boundaryFaceValues(phi, boundary);
    gradient(phi.values(), boundary, grad);
}

void GradientScheme::checkSizes(std::span<const double> phi, std::span<const double> boundaryValues,
                                std::span<Vec3> grad) const {
    const auto nCells = static_cast<std::size_t>(mesh_.nCells());
    const auto nBoundary = static_cast<std::size_t>(mesh_.nFaces() - mesh_.nInternalFaces());
    if (phi.size() < nCells || boundaryValues.size() < nBoundary || grad.size() < nCells)
        throw std::invalid_argument("gradient: phi, boundaryValues or grad does not match the mesh sizes");
}

std::vector<Mat3> GradientScheme::emptyProjectors() const {
    const auto& g = mesh_.geometry();
    std::vector<Mat3> projectors;
    for (const auto& p : mesh_.patches()) {
        if (p.type != mesh::PatchType::empty) continue;
        if (projectors.empty()) projectors.assign(mesh_.nCells(), Mat3::Zero());
        for (Index f = p.start; f < p.start + p.size; ++f) {
            // Gram-Schmidt: front and back share one direction, a 1-D mesh has two.
            Mat3& e = projectors[mesh_.owner()[f]];
            const Vec3 n = g.Sf[f] / g.magSf[f];
            const Vec3 v = n - e * n;
            if (v.norm() > 0.1) e += (v / v.norm()) * (v / v.norm()).transpose();
        }
    }
    return projectors;
}

void boundaryFaceValues(const fields::CellField<double>& phi, std::span<double> out) {
    const auto& mesh = phi.mesh();
    const Index nInternal = mesh.nInternalFaces();
    if (out.size() < static_cast<std::size_t>(mesh.nFaces() - nInternal))
        throw std::invalid_argument("boundaryFaceValues: output smaller than the number of boundary faces");
    for (Index p = 0; p < static_cast<Index>(mesh.patches().size()); ++p) {
        const auto& patch = mesh.patches()[p];
        if (!phi.hasBoundary(p))
            throw InputError("field " + phi.name() + " has no condition on patch \"" + patch.name + "\"");
        const auto values = phi.boundary(p).values();
        std::copy(values.begin(), values.end(), out.begin() + (patch.start - nInternal));
    }
}

}  // namespace numels::fvm

template class numels::registry::Registry<numels::fvm::GradientScheme>;

namespace {
// Created at load time so that `numels list` shows the family even when empty.
[[maybe_unused]] const auto& announced = numels::registry::Registry<numels::fvm::GradientScheme>::instance();
}  // namespace
