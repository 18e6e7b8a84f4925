#pragma once
// barge: a box with a rounded bilge, flat ends (transoms at bow and stern),
// wall-sided up to its deck. Sections: the flat bottom from the centre
// plane, a quarter circle of radius R, the vertical side; the contour
// coordinate is z on the side and continues below it by the arc length.
// Exact: displaced volume L (B T - (4 - pi) R^2 / 2) [a quarter circle of
// radius R less than the box on each side], waterplane L B.
//   "form": {"type": "barge", "length": 4, "beam": 1, "draft": 0.2, "depth": 0.4, "bilgeRadius": 0.05}
#include "mesh/HullForm.hpp"

namespace numels::mesh {

class BargeHull : public HullForm {
public:
    BargeHull(const HullFormContext& context, const Dict& dict);
    static ParamSpec parameters();

    double length() const override { return length_; }
    double beam() const override { return beam_; }
    double draft() const override { return draft_; }
    double freeboard() const override { return depth_ - draft_; }
    double keelCoordinate() const override;
    Eigen::Vector2d section(double x, double s) const override;
    bool flatBottom() const override { return true; }
    bool transomStern() const override { return true; }
    bool transomBow() const override { return true; }
    double chineCoordinate() const override;
    std::vector<double> knuckles() const override;

private:
    double bilgeTop() const { return -draft_ + radius_; }  ///< z where the side meets the bilge

    double length_, beam_, draft_, depth_, radius_;
};

}  // namespace numels::mesh
