#pragma once
// box: an axis-aligned box between two corners, the intersection of six
// half-spaces; a cell takes its exact cut fraction (PlaneClipping.hpp).
//   {"type": "box", "min": [0, 0, -1], "max": [0.5, 1, 1], "value": 1}
#include "fields/PlaneClipping.hpp"
#include "fields/Region.hpp"

#include <array>

namespace numels::regions {

class Box : public fields::Region {
public:
    Box(const fields::RegionContext&, const Dict& dict);
    static ParamSpec parameters();
    bool contains(const Vec3& x) const override {
        return (x.array() >= min_.array()).all() && (x.array() <= max_.array()).all();
    }
    std::optional<double> volumeFraction(std::span<const fields::Tetrahedron> cell) const override {
        return fields::fractionInside(cell, faces_);
    }

private:
    Vec3 min_, max_;
    std::array<fields::Plane, 6> faces_;
};

}  // namespace numels::regions
