#include "WigleyHull.hpp"

#include "registry/Registrar.hpp"

#include <algorithm>

namespace numels::mesh {

ParamSpec WigleyHull::parameters() {
    ParamSpec spec;
    spec.required("length", ParamType::number, "m", "L, stern post to stem")
        .required("beam", ParamType::number, "m", "B, breadth at the waterline amidships")
        .required("draft", ParamType::number, "m", "T, keel below the waterline");
    return spec;
}

WigleyHull::WigleyHull(const HullFormContext&, const Dict& dict)
    : length_(dict.get<double>("length")), beam_(dict.get<double>("beam")), draft_(dict.get<double>("draft")) {
    for (const char* key : {"length", "beam", "draft"})
        if (!(dict.get<double>(key) > 0))
            dict.fail("expected a positive length, found " + Dict::show(dict.json().at(key)), key);
}

Eigen::Vector2d WigleyHull::section(double x, double s) const {
    const double xi = std::clamp(2.0 * x / length_, -1.0, 1.0);
    const double zeta = std::clamp(s / draft_, -1.0, 0.0);
    return {0.5 * beam_ * (1 - xi * xi) * (1 - zeta * zeta), s};
}

namespace {
const registry::Registrar<HullForm, WigleyHull> registerWigley{
    "wigley", "the parabolic Wigley hull (L, B, T), wall-sided above the waterline", WigleyHull::parameters()};
}

}  // namespace numels::mesh
