#include "StillWaterAlpha.hpp"

#include "WetFaceArea.hpp"
#include "fields/FieldStore.hpp"
#include "mesh/PolyMesh.hpp"
#include "registry/Registrar.hpp"

namespace numels::boundary {

StillWaterAlpha::StillWaterAlpha(const fields::PatchContext& context, const Dict&)
    : InflowAlpha(context), gravity_(context.fields.gravity("stillWaterAlpha")) {
    update(0.0);
    values_ = inflow_;
}

ParamSpec StillWaterAlpha::parameters() { return {}; }

void StillWaterAlpha::update(double) {
    const auto& points = mesh_.points();
    const auto& g = mesh_.geometry();
    const double gNorm = gravity_.g.norm();
    // Depth below the level: gh / |g|, linear in x.
    const auto depth = [&](const Vec3& x) { return gravity_.gh(x) / gNorm; };
    std::vector<Vec3> corners;
    for (Index i = 0; i < size(); ++i) {
        const Index f = patch().start + i;
        corners.clear();
        for (Index v : mesh_.faces()[f]) corners.push_back(points[v]);
        inflow_[i] = wetPart(corners, g.Cf[f], depth).fraction;
    }
}

namespace {
const registry::Registrar<fields::PatchField<double>, StillWaterAlpha> registerStillWater{
    "stillWaterAlpha",
    "far field: inflow alpha is the face's fraction below the still-water level (fixed in space), outflow zero gradient",
    StillWaterAlpha::parameters()};
}

}  // namespace numels::boundary
