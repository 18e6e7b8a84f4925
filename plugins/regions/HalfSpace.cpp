#include "HalfSpace.hpp"

#include "registry/Registrar.hpp"

namespace numels::regions {

HalfSpace::HalfSpace(const fields::RegionContext&, const Dict& dict)
    : point_(dict.get<Vec3>("point")), normal_(dict.get<Vec3>("normal")) {
    if (normal_.norm() == 0) dict.fail("expected a non-zero normal", "normal");
    normal_.normalize();
    plane_ = {normal_, normal_.dot(point_)};
}

ParamSpec HalfSpace::parameters() {
    ParamSpec s;
    s.required("point", ParamType::vector, "m", "a point on the plane")
        .required("normal", ParamType::vector, "", "plane normal, pointing out of the region");
    return s;
}

namespace {
const registry::Registrar<fields::Region, HalfSpace> registerHalfSpace{
    "halfSpace", "one side of a plane (the normal points out)", HalfSpace::parameters()};
}

}  // namespace numels::regions
