// The regions' cut fractions through setInitialValues: plane-bounded regions
// exactly on warped meshes.
#include "FieldTestSupport.hpp"
#include "MeshTestSupport.hpp"

#include "InputError.hpp"
#include "fields/InitialValues.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace numels {
namespace {

double integral(const fields::CellField<double>& f) {
    double s = 0;
    for (Index c = 0; c < f.size(); ++c) s += f[c] * f.mesh().geometry().V[c];
    return s;
}

fields::CellField<double> initialAlpha(const mesh::PolyMesh& mesh, const std::string& json) {
    fields::CellField<double> alpha("alpha", mesh, 0.0);
    fields::setInitialValues(alpha, Dict::parse(json, "case.json"));
    return alpha;
}

const Vec3 unitBox(1, 1, 1);

TEST(RegionFraction, HalfSpaceFillsAWarpedMeshWithTheAnalyticVolume) {
    // The plane x + 2y + 3z = 2.1 through the unit box: its volume below by
    // inclusion-exclusion of the corner simplices (PlaneClippingTest's check
    // of the same formula), here summed by hand for this plane.
    const auto mesh = test::warpedMesh(*test::boxMesh(unitBox, 6, 5, 7), unitBox, Vec3(1.0 / 6, 1.0 / 5, 1.0 / 7), 0.3, 11);
    const auto alpha = initialAlpha(*mesh, R"({"value": 0, "regions": [{"type": "halfSpace", "point": [0, 0, 0.7],
        "normal": [1, 2, 3], "value": 1}]})");
    const Vec3 a(1, 2, 3);
    const double d = 2.1;
    double sum = 0;
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 v(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
        const double r = std::max(0.0, d - a.dot(v));
        sum += ((corner & 1) ^ ((corner >> 1) & 1) ^ ((corner >> 2) & 1) ? -1.0 : 1.0) * r * r * r;
    }
    const double exact = sum / 36;
    EXPECT_NEAR(integral(alpha), exact, 1e-12 * exact);  // measured 3.8e-16
    for (Index c = 0; c < alpha.size(); ++c) {
        EXPECT_GE(alpha[c], 0.0);
        EXPECT_LE(alpha[c], 1.0);
    }
}

TEST(RegionFraction, BoxFillsAWarpedMeshWithItsVolume) {
    const auto mesh = test::warpedMesh(*test::boxMesh(unitBox, 7, 6, 5), unitBox, Vec3(1.0 / 7, 1.0 / 6, 1.0 / 5), 0.3, 3);
    const auto alpha = initialAlpha(*mesh, R"({"value": 0, "regions": [{"type": "box", "min": [0.21, 0.13, 0.34],
        "max": [0.66, 0.81, 0.9], "value": 1}]})");
    const double exact = 0.45 * 0.68 * 0.56;
    EXPECT_NEAR(integral(alpha), exact, 1e-12 * exact);  // measured 3.2e-16
}

TEST(RegionFraction, ACutCellTakesTheShareOfEachValue) {
    // One cell cut at y = 0.3 by a half-space of 2 over a background of 5.
    const auto mesh = test::boxMesh(unitBox, 1, 1, 1);
    const auto alpha = initialAlpha(*mesh, R"({"value": 5, "regions": [{"type": "halfSpace", "point": [0, 0.3, 0],
        "normal": [0, 1, 0], "value": 2}]})");
    EXPECT_NEAR(alpha[0], 0.3 * 2 + 0.7 * 5, 1e-14);
}

TEST(RegionFraction, ALaterRegionBlendsOverWhatTheEarlierLeft) {
    // Water below y = 0.5, then a box of air over x < 0.25: the cell
    // [0, 0.5]^2 keeps water in 0.25 <= x <= 0.5, y <= 0.5, half of it.
    const auto mesh = test::boxMesh(unitBox, 2, 2, 1);
    const auto alpha = initialAlpha(*mesh, R"({"value": 0, "regions": [
        {"type": "halfSpace", "point": [0, 0.5, 0], "normal": [0, 1, 0], "value": 1},
        {"type": "box", "min": [-1, -1, -1], "max": [0.25, 2, 2], "value": 0}]})");
    EXPECT_NEAR(integral(alpha), 0.5 * 0.75, 1e-14);
}

TEST(RegionFraction, CurvedRegionsAreSampledByDefault) {
    // No "samples": the circle is still sampled (4^3 points a tetrahedron), not
    // decided by cell centres. Measured: 1.1e-3 relative (the centre rule: 5e-2).
    const auto mesh = test::unitSquare(32);
    const std::string circle = R"({"type": "cylinder", "centre": [0.5, 0.75, 0], "radius": 0.15, "value": 1})";
    const double exact = std::numbers::pi * 0.15 * 0.15 * 0.1;
    const double sampled = integral(initialAlpha(*mesh, R"({"value": 0, "regions": [)" + circle + "]}"));
    const double centres = integral(initialAlpha(*mesh, R"({"value": 0, "samples": 1, "regions": [)" + circle + "]}"));
    EXPECT_NEAR(sampled, exact, 2e-3 * exact);
    EXPECT_GT(std::abs(centres - exact), 5 * std::abs(sampled - exact));
}

}  // namespace
}  // namespace numels
