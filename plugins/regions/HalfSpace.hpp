#pragma once
// halfSpace: the side of a plane that its normal points away from,
// {x : (x - point) . normal <= 0}; a cell takes its exact cut fraction
// (PlaneClipping.hpp), on any polyhedral cell. Water below z = 0 is
//   {"type": "halfSpace", "point": [0, 0, 0], "normal": [0, 0, 1], "value": 1}
#include "fields/PlaneClipping.hpp"
#include "fields/Region.hpp"

namespace numels::regions {

class HalfSpace : public fields::Region {
public:
    HalfSpace(const fields::RegionContext&, const Dict& dict);
    static ParamSpec parameters();
    bool contains(const Vec3& x) const override { return (x - point_).dot(normal_) <= 0.0; }
    std::optional<double> volumeFraction(std::span<const fields::Tetrahedron> cell) const override {
        return fields::fractionInside(cell, {&plane_, 1});
    }

private:
    Vec3 point_, normal_;
    fields::Plane plane_;
};

}  // namespace numels::regions
