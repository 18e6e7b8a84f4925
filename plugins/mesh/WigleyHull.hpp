#pragma once
// wigley: the parabolic hull of the ITTC cooperative tests,
//   y(x, z) = (B/2) (1 - (2x/L)^2) (1 - (z/T)^2),  -L/2 <= x <= L/2, -T <= z <= 0,
// wall-sided above the waterline (y(x, 0) up to the domain top). Its exact
// hydrostatics: V = (4/9) L B T, KB = 5T/8, BM = 3B^2/(35T)
// (tests/verification/data/wigley_hull_geometry.csv).
//   "form": {"type": "wigley", "length": 4, "beam": 0.4, "draft": 0.25}
#include "mesh/HullForm.hpp"

namespace numels::mesh {

class WigleyHull : public HullForm {
public:
    WigleyHull(const HullFormContext& context, const Dict& dict);
    static ParamSpec parameters();

    double length() const override { return length_; }
    double beam() const override { return beam_; }
    double draft() const override { return draft_; }
    double keelCoordinate() const override { return -draft_; }
    Eigen::Vector2d section(double x, double s) const override;

private:
    double length_, beam_, draft_;
};

}  // namespace numels::mesh
