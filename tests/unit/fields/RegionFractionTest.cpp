// The regions' cut fractions through setInitialValues: plane-bounded regions
// exactly on warped meshes, the sinusoidal surface to its stated accuracy.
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
    EXPECT_NEAR(test::volumeIntegral(alpha), exact, 1e-12 * exact);  // measured 3.8e-16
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
    EXPECT_NEAR(test::volumeIntegral(alpha), exact, 1e-12 * exact);  // measured 3.2e-16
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
    EXPECT_NEAR(test::volumeIntegral(alpha), 0.5 * 0.75, 1e-14);
}

TEST(RegionFraction, CurvedRegionsAreSampledByDefault) {
    // No "samples": the circle is still sampled (4^3 points a tetrahedron), not
    // decided by cell centres. Measured: 1.1e-3 relative (the centre rule: 5e-2).
    const auto mesh = test::unitSquare(32);
    const std::string circle = R"({"type": "cylinder", "centre": [0.5, 0.75, 0], "radius": 0.15, "value": 1})";
    const double exact = std::numbers::pi * 0.15 * 0.15 * 0.1;
    const double sampled = test::volumeIntegral(initialAlpha(*mesh, R"({"value": 0, "regions": [)" + circle + "]}"));
    const double centres = test::volumeIntegral(initialAlpha(*mesh, R"({"value": 0, "samples": 1, "regions": [)" + circle + "]}"));
    EXPECT_NEAR(sampled, exact, 2e-3 * exact);
    EXPECT_GT(std::abs(centres - exact), 5 * std::abs(sampled - exact));
}

// A 2-D tank x in [x0, x0 + 1], y in [0, 1] (y up), depth 0.1, under
// h(x) = 0.5 + 0.1 cos(2 pi x / 0.8 + 30 deg).
struct SinusoidalTank {
    double x0 = 0.0137, length = 1, depth = 0.1, level = 0.5, amplitude = 0.1, wavelength = 0.8;
    double phase = std::numbers::pi / 6;
    double k() const { return 2 * std::numbers::pi / wavelength; }
    /// The integral of h over [a, b].
    double water(double a, double b) const {
        return level * (b - a) + amplitude * (std::sin(k() * b + phase) - std::sin(k() * a + phase)) / k();
    }
    std::unique_ptr<mesh::PolyMesh> mesh(int nx, int ny) const {
        return test::movedMesh(*test::boxMesh(Vec3(length, 1, depth), nx, ny, 1),
                               [&](const Vec3& p) { return Vec3(p + Vec3(x0, 0, 0)); });
    }
    std::string region(int segments) const {
        return R"({"value": 0, "regions": [{"type": "sinusoidalSurface", "level": 0.5, "amplitude": 0.1,
            "wavelength": 0.8, "phase": 30, "up": [0, 1, 0], "segmentsPerWavelength": )" +
               std::to_string(segments) + R"(, "value": 1}]})";
    }
};

TEST(RegionFraction, SinusoidalSurfaceHoldsTheIntegralOfItsHeight) {
    const SinusoidalTank tank;
    const auto mesh = tank.mesh(40, 30);
    const double exact = tank.depth * tank.water(tank.x0, tank.x0 + tank.length);
    // Segments of ds = 0.8 mm: whole segments carry their exact water; the two
    // cut by the tank's ends err by at most amplitude (k ds)^2 / 12 * ds *
    // depth each, 1.1e-9 of the volume together. Measured 6e-11 (and 1.3e-7
    // with 50 segments a wavelength).
    EXPECT_NEAR(test::volumeIntegral(initialAlpha(*mesh, tank.region(1000))), exact, 1.1e-9 * exact);
}

TEST(RegionFraction, SinusoidalSurfaceColumnsHaveTheMeanHeightOverThem) {
    // Each column of cells holds depth * (integral of h over its width): with
    // N segments a wavelength the error is below amplitude (2 pi / N)^2 / 12
    // times the column width. Measured, as a mean height: 1.5e-5 m for N = 50
    // (bound 1.3e-4 m), 1.7e-9 m for N = 1000 (bound 3.3e-7 m).
    const SinusoidalTank tank;
    const int nx = 40, ny = 30;
    const auto mesh = tank.mesh(nx, ny);
    auto worstColumnError = [&](int segments) {
        const auto alpha = initialAlpha(*mesh, tank.region(segments));
        std::vector<double> column(nx, 0.0);
        const double dx = tank.length / nx;
        for (Index c = 0; c < alpha.size(); ++c) {
            const int i = static_cast<int>((mesh->geometry().C[c].x() - tank.x0) / dx);
            column[i] += alpha[c] * mesh->geometry().V[c];
        }
        double worst = 0;
        for (int i = 0; i < nx; ++i) {
            const double a = tank.x0 + i * dx;
            worst = std::max(worst, std::abs(column[i] / tank.depth - tank.water(a, a + dx)) / dx);  // a height [m]
        }
        return worst;
    };
    const double bound50 = tank.amplitude * std::pow(2 * std::numbers::pi / 50, 2) / 12;
    const double e50 = worstColumnError(50), e1000 = worstColumnError(1000);
    EXPECT_LT(e50, bound50);
    EXPECT_LT(e1000, bound50 / 400);
    EXPECT_GT(e50, 0.01 * bound50);  // the segments do show at N = 50: the check can fail
}

TEST(RegionFraction, SinusoidalSurfaceNeedsAHorizontalDirection) {
    const auto mesh = test::unitSquare(2);
    try {
        initialAlpha(*mesh, R"({"regions": [{"type": "sinusoidalSurface", "level": 0.5, "amplitude": 0.1,
            "wavelength": 1, "up": [0, 1, 0], "direction": [1, 1, 0], "value": 1}]})");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), testing::HasSubstr("perpendicular to \"up\""));
    }
    try {
        initialAlpha(*mesh, R"({"regions": [{"type": "sinusoidalSurface", "level": 0.5, "amplitude": 0.1,
            "wavelength": 1, "value": 1}]})");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), testing::HasSubstr("\"up\""));
    }
}

}  // namespace
}  // namespace numels
