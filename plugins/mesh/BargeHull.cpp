#include "BargeHull.hpp"

#include "registry/Registrar.hpp"

#include <cmath>
#include <numbers>

namespace numels::mesh {

ParamSpec BargeHull::parameters() {
    ParamSpec spec;
    spec.required("length", ParamType::number, "m", "L, transom to transom")
        .required("beam", ParamType::number, "m", "B")
        .required("draft", ParamType::number, "m", "T, keel below the waterline")
        .required("depth", ParamType::number, "m", "D, deck above the keel")
        .optional("bilgeRadius", ParamType::number, 0.0, "m", "R, of the rounded bilge (0: a sharp corner)");
    return spec;
}

BargeHull::BargeHull(const HullFormContext&, const Dict& dict)
    : length_(dict.get<double>("length")), beam_(dict.get<double>("beam")), draft_(dict.get<double>("draft")),
      depth_(dict.get<double>("depth")), radius_(dict.get<double>("bilgeRadius")) {
    for (const char* key : {"length", "beam", "draft", "depth"})
        if (!(dict.get<double>(key) > 0))
            dict.fail("expected a positive length, found " + Dict::show(dict.json().at(key)), key);
    if (!(radius_ >= 0 && radius_ < 0.5 * beam_ && radius_ < draft_))
        dict.fail("expected a bilge radius from 0 to below half the beam and the draft, found " +
                      Dict::show(dict.json().at("bilgeRadius")),
                  "bilgeRadius");
    if (draft_ >= depth_)
        dict.fail("the draft (" + Dict::show(dict.json().at("draft")) + " m) is not below the deck (depth " +
                      Dict::show(dict.json().at("depth")) + " m above the keel)",
                  "draft");
}

double BargeHull::keelCoordinate() const { return bilgeTop() - 0.5 * std::numbers::pi * radius_ - (0.5 * beam_ - radius_); }

double BargeHull::chineCoordinate() const { return bilgeTop() - 0.25 * std::numbers::pi * radius_; }

std::vector<double> BargeHull::knuckles() const {
    if (radius_ == 0) return {bilgeTop()};
    const double arc = 0.5 * std::numbers::pi * radius_;
    return {bilgeTop() - arc, chineCoordinate(), bilgeTop()};
}

Eigen::Vector2d BargeHull::section(double, double s) const {
    const double top = bilgeTop(), arc = 0.5 * std::numbers::pi * radius_;
    if (s >= top) return {0.5 * beam_, s};
    if (s >= top - arc) {
        const double angle = (top - s) / radius_;  // 0 at the side, pi/2 at the bottom
        return {0.5 * beam_ - radius_ + radius_ * std::cos(angle), top - radius_ * std::sin(angle)};
    }
    return {0.5 * beam_ - radius_ - (top - arc - s), -draft_};
}

namespace {
const registry::Registrar<HullForm, BargeHull> registerBarge{
    "barge", "a box with a rounded bilge and flat ends (L, B, T, D, R)", BargeHull::parameters()};
}

}  // namespace numels::mesh
