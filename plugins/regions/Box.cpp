#include "Box.hpp"

#include "registry/Registrar.hpp"

namespace numels::regions {

Box::Box(const fields::RegionContext&, const Dict& dict) : min_(dict.get<Vec3>("min")), max_(dict.get<Vec3>("max")) {
    if ((max_.array() < min_.array()).any()) dict.fail("max is below min in some direction", "max");
    for (int k = 0; k < 3; ++k) {
        faces_[2 * k] = {Vec3::Unit(k), max_[k]};       // x_k <= max_k
        faces_[2 * k + 1] = {-Vec3::Unit(k), -min_[k]};  // x_k >= min_k
    }
}

ParamSpec Box::parameters() {
    ParamSpec s;
    s.required("min", ParamType::vector, "m", "lower corner").required("max", ParamType::vector, "m", "upper corner");
    return s;
}

namespace {
const registry::Registrar<fields::Region, Box> registerBox{"box", "axis-aligned box", Box::parameters()};
}

}  // namespace numels::regions
