#include "waves/ZoneExtent.hpp"

#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace numels::waves {

void ZoneExtent::declare(ParamSpec& spec, const std::string& defaultBlending, double defaultExponent) {
    spec.required("from", ParamType::vector, "m", "where the zone starts (weight 0), mesh coordinates")
        .required("to", ParamType::vector, "m", "where the weight reaches 1 (and stays 1 beyond)")
        .choice("blending", {"exponential", "sine", "linear"}, defaultBlending,
                "how the weight rises from `from` to `to`")
        .optional("exponent", ParamType::number, defaultExponent, "", "n of the exponential blending");
}

ZoneExtent::ZoneExtent(const mesh::PolyMesh& mesh, const Dict& dict, const std::string& zoneName)
    : blending_(dict.get<std::string>("blending")), exponent_(dict.get<double>("exponent")) {
    const Vec3 from = dict.get<Vec3>("from"), to = dict.get<Vec3>("to");
    const Vec3 along = to - from;
    const double length2 = along.squaredNorm();
    if (!(length2 > 0)) dict.fail("`from` and `to` must differ: the zone runs from one to the other", "to");
    if (!(exponent_ > 0)) dict.fail("expected an exponent > 0", "exponent");
    const auto& C = mesh.geometry().C;
    for (Index c = 0; c < mesh.nCells(); ++c) {
        const double xi = (C[c] - from).dot(along) / length2;
        if (xi <= 0) continue;
        cells_.push_back(c);
        weights_.push_back(weight(std::min(xi, 1.0)));
    }
    const bool owned = std::any_of(cells_.begin(), cells_.end(), [&](Index c) { return c < mesh.nOwnedCells(); });
    if (!mesh.communicator().any(owned))
        dict.fail("zone \"" + zoneName + "\" holds no cell of the mesh: no cell centre lies past `from` towards `to`");
}

double ZoneExtent::weight(double xi) const {
    if (blending_ == "linear") return xi;
    if (blending_ == "sine") {
        const double s = std::sin(0.5 * std::numbers::pi * xi);
        return s * s;
    }
    return (std::exp(std::pow(xi, exponent_)) - 1.0) / (std::numbers::e - 1.0);
}

}  // namespace numels::waves
