// The wet part of a face below a surface: exact for a plane, on a square and
// on a hexagon, with the wet part's centroid.
#include "WetFaceArea.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace numels::boundary {
namespace {

TEST(WetFaceArea, APlaneCutsASquareFaceByItsDepth) {
    // The unit square in the x-z plane; water below z = 0.3.
    const std::vector<Vec3> square{{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}};
    const Vec3 centre(0.5, 0, 0.5);
    const WetPart part = wetPart(square, centre, [](const Vec3& x) { return 0.3 - x.z(); });
    EXPECT_NEAR(part.fraction, 0.3, 1e-14);
    EXPECT_NEAR((part.centroid - Vec3(0.5, 0, 0.15)).norm(), 0.0, 1e-14);
    EXPECT_EQ(wetPart(square, centre, [](const Vec3& x) { return -1 - x.z(); }).fraction, 0.0);
    EXPECT_EQ(wetPart(square, centre, [](const Vec3& x) { return 2 - x.z(); }).fraction, 1.0);
    // A sloping plane z = 0.2 + 0.4 x: the wet trapezium has area 0.4.
    const WetPart slope = wetPart(square, centre, [](const Vec3& x) { return 0.2 + 0.4 * x.x() - x.z(); });
    EXPECT_NEAR(slope.fraction, 0.4, 1e-14);
}

TEST(WetFaceArea, AHexagonHalfUnderWaterHasHalfItsArea) {
    std::vector<Vec3> hexagon;
    for (int i = 0; i < 6; ++i) {
        const double a = std::numbers::pi / 3 * i;
        hexagon.push_back({std::cos(a), 0, std::sin(a)});
    }
    const WetPart part = wetPart(hexagon, Vec3::Zero(), [](const Vec3& x) { return -x.z(); });
    EXPECT_NEAR(part.fraction, 0.5, 1e-14);
    EXPECT_LT(part.centroid.z(), 0.0);
    EXPECT_NEAR(part.centroid.x(), 0.0, 1e-14);
}

}  // namespace
}  // namespace numels::boundary
