#include "waves/Zones.hpp"

#include "mesh/PolyMesh.hpp"

#include <algorithm>
#include <cmath>

namespace numels::waves {

Zones::Zones(const Dict& zonesSection, const mesh::PolyMesh& mesh, const fields::FieldStore& store) : mesh_(mesh) {
    if (!zonesSection.isObject()) zonesSection.fail("expected an object of named zones: {\"outlet\": {\"type\": ...}}");
    for (const auto& name : zonesSection.keys())
        zones_.push_back(registry::Registry<Zone>::instance().create({mesh, store, name}, zonesSection.sub(name)));
    const auto n = static_cast<std::size_t>(mesh.nCells());
    rate_.assign(n, 0.0);
    alphaRate_.assign(n, 0.0);
    alphaTarget_.assign(n, 0.0);
    target_.assign(n, Vec3::Zero());
}

void Zones::update(double t, std::span<const Vec3> U) {
    std::fill(rate_.begin(), rate_.end(), 0.0);
    std::fill(target_.begin(), target_.end(), Vec3::Zero());
    for (const auto& zone : zones_) zone->addVelocityRelaxation(t, U, rate_, target_);
    for (std::size_t c = 0; c < rate_.size(); ++c)
        if (rate_[c] > 0) target_[c] /= rate_[c];
}

void Zones::relaxAlpha(fields::CellField<double>& alpha, double t, double dt) {
    std::fill(alphaRate_.begin(), alphaRate_.end(), 0.0);
    std::fill(alphaTarget_.begin(), alphaTarget_.end(), 0.0);
    for (const auto& zone : zones_) zone->addAlphaRelaxation(t, alphaRate_, alphaTarget_);
    for (Index c = 0; c < mesh_.nCells(); ++c) {
        if (!(alphaRate_[c] > 0)) continue;
        const double target = alphaTarget_[c] / alphaRate_[c];
        alpha[c] = target + (alpha[c] - target) * std::exp(-alphaRate_[c] * dt);
    }
    alpha.correctBoundary();  // on every rank: halo exchanges are collective
}

}  // namespace numels::waves
