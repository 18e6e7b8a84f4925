#include "VerticalDamping.hpp"

#include "fields/FieldStore.hpp"
#include "registry/Registrar.hpp"

#include <cmath>

namespace numels::waves {

ParamSpec VerticalDamping::parameters() {
    ParamSpec s;
    ZoneExtent::declare(s, "exponential", 2.0);
    s.optional("f1", ParamType::number, 10.0, "1/s", "linear damping coefficient (Choi & Yoon's f1)")
        .optional("f2", ParamType::number, 10.0, "1/m", "quadratic damping coefficient (f2, times |w|)");
    return s;
}

VerticalDamping::VerticalDamping(const ZoneContext& context, const Dict& dict)
    : store_(context.fields), extent_(context.mesh, dict, context.name), f1_(dict.get<double>("f1")),
      f2_(dict.get<double>("f2")) {
    if (!(f1_ >= 0)) dict.fail("expected f1 >= 0 [1/s]", "f1");
    if (!(f2_ >= 0)) dict.fail("expected f2 >= 0 [1/m]", "f2");
    if (f1_ == 0 && f2_ == 0) dict.fail("f1 and f2 are both 0: the zone would not damp");
    store_.gravity("zone \"" + context.name + "\"");
}

void VerticalDamping::addVelocityRelaxation(double, std::span<const Vec3> U, std::span<double> rate,
                                            std::span<Vec3> rateTarget) const {
    // The target is the velocity without its vertical part: relaxing towards
    // it damps w alone. Up in mesh components, as U is.
    const Vec3 up = -store_.gravity("verticalDamping").g.normalized();
    for (std::size_t i = 0; i < extent_.cells().size(); ++i) {
        const Index c = extent_.cells()[i];
        const double w = U[c].dot(up);
        const double r = (f1_ + f2_ * std::abs(w)) * extent_.weights()[i];
        rate[c] += r;
        rateTarget[c] += r * (U[c] - w * up);
    }
}

namespace {
const registry::Registrar<Zone, VerticalDamping> registerVerticalDamping{
    "verticalDamping", "passive wave damping of the vertical velocity (Choi & Yoon 2009), blended weight",
    VerticalDamping::parameters()};
}

}  // namespace numels::waves
