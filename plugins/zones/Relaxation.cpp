#include "Relaxation.hpp"

#include "fields/FieldStore.hpp"
#include "fields/PlaneClipping.hpp"
#include "mesh/PolyMesh.hpp"
#include "motion/MeshPlacement.hpp"
#include "registry/Registrar.hpp"
#include "waves/Wave.hpp"

namespace numels::waves {

ParamSpec Relaxation::parameters() {
    ParamSpec s;
    ZoneExtent::declare(s, "exponential", 3.5);
    s.choice("target", {"stillWater", "wave"}, "stillWater", "what the flow is relaxed towards")
        .required("rate", ParamType::number, "1/s", "the relaxation rate where the weight is 1");
    return s;
}

Relaxation::Relaxation(const ZoneContext& context, const Dict& dict)
    : mesh_(context.mesh), store_(context.fields), extent_(context.mesh, dict, context.name),
      rate_(dict.get<double>("rate")) {
    if (!(rate_ > 0)) dict.fail("expected a rate > 0 [1/s]", "rate");
    store_.gravity("zone \"" + context.name + "\"");
    if (dict.get<std::string>("target") == "wave") wave_ = &store_.wave("zone \"" + context.name + "\"");
    tets_.resize(extent_.cells().size());
    for (std::size_t i = 0; i < tets_.size(); ++i) fields::cellTetrahedra(mesh_, extent_.cells()[i], tets_[i]);
}

double Relaxation::targetFraction(std::size_t i, double t, Vec3& velocity) const {
    const auto& placement = store_.placement();
    const Index c = extent_.cells()[i];
    // Water lies below a plane n . y <= offset: still water by the store's
    // gravity (mesh components, its level where the mesh is); under a wave
    // the tangent plane at the cell, up . y <= level + eta + slope e . (y - x)
    // in inertial coordinates y = p + R (y_m - c), so in mesh ones
    // (R^T n) . y_m <= offset - n . (p - R c).
    const fields::Gravity& gravity = store_.gravity("relaxation");
    fields::Plane below{-gravity.g.normalized(), gravity.referenceLevel};
    velocity = Vec3::Zero();
    if (wave_) {
        const Vec3 x = placement.toInertialPoint(mesh_.geometry().C[c]);
        const double eta = wave_->elevation(x, t), s = wave_->slope(x, t);
        const Vec3 n = wave_->up() - s * wave_->direction();
        const double offset = wave_->stillWaterLevel() + eta - s * wave_->direction().dot(x);
        below = {placement.toMeshVector(n), offset - n.dot(placement.toInertialPoint(Vec3::Zero()))};
        velocity = wave_->velocity(x, t);
    }
    const double f = fields::fractionInside(tets_[i], {&below, 1});
    velocity *= f;
    return f;
}

void Relaxation::addVelocityRelaxation(double t, std::span<const Vec3>, std::span<double> rate,
                                       std::span<Vec3> rateTarget) const {
    const auto& placement = store_.placement();
    for (std::size_t i = 0; i < tets_.size(); ++i) {
        const Index c = extent_.cells()[i];
        const double r = rate_ * extent_.weights()[i];
        Vec3 velocity;
        targetFraction(i, t, velocity);
        rate[c] += r;
        rateTarget[c] += r * placement.toMeshVector(velocity);
    }
}

void Relaxation::addAlphaRelaxation(double t, std::span<double> rate, std::span<double> rateTarget) const {
    for (std::size_t i = 0; i < tets_.size(); ++i) {
        const Index c = extent_.cells()[i];
        const double r = rate_ * extent_.weights()[i];
        Vec3 velocity;
        rate[c] += r;
        rateTarget[c] += r * targetFraction(i, t, velocity);
    }
}

namespace {
const registry::Registrar<Zone, Relaxation> registerRelaxation{
    "relaxation", "forcing zone: velocity and alpha relaxed towards still water or the wave, blended weight",
    Relaxation::parameters()};
}

}  // namespace numels::waves
