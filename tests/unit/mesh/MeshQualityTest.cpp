// checkQuality against OpenFOAM's checkMesh (v1912) on the two OpenFOAM
// fixtures (figures in their README.md files), and the errors it reports.
#include "DartMesh.hpp"
#include "MeshTestSupport.hpp"

#include "OpenFoamMesh.hpp"
#include "mesh/MeshQuality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace numels::mesh::test {
namespace {

// checkMesh prints 16 significant digits; 1e-12 (in degrees, or relative for the
// volume) leaves room for the round-off of the sums and ratios behind each figure.
constexpr double checkMeshDigits = 1e-12;

// An exactly orthogonal face has cos = 1 up to a rounding error or two, and acos
// turns cos = 1 - 2 eps into an angle of sqrt(4 eps) rad, 1.7e-6 degrees.
const double roundOffAngle = std::acos(1.0 - 2.0 * std::numeric_limits<double>::epsilon()) * 180.0 / std::numbers::pi;

bool hasError(const QualityReport& r, const std::string& text) {
    return std::any_of(r.errors.begin(), r.errors.end(),
                       [&](const std::string& e) { return e.find(text) != std::string::npos; });
}

TEST(MeshQuality, SmallPolyMeshFiguresMatchCheckMesh) {
    // checkMesh: Max aspect ratio = 2, Total volume = 3,
    // Mesh non-orthogonality Max: 23.33392766120055 average: 19.91427656830079,
    // Max skewness = 0.5326351900334024.
    const auto report = checkQuality(*OpenFoamMesh::read(fixture("smallPolyMesh/constant/polyMesh")));
    EXPECT_TRUE(report.errors.empty());
    EXPECT_NEAR(report.totalVolume, 3.0, 1e-14);
    EXPECT_NEAR(report.maxAspectRatio, 2.0, 1e-14);
    EXPECT_NEAR(report.maxNonOrthogonality, 23.33392766120055, checkMeshDigits);
    EXPECT_NEAR(report.averageNonOrthogonality, 19.91427656830079, checkMeshDigits);
    EXPECT_NEAR(report.maxSkewness, 0.5326351900334024, 1e-14);
}

TEST(MeshQuality, DamBreakFiguresMatchCheckMesh) {
    // checkMesh: Max aspect ratio = 2.350932703541918, Total volume = 0.004962599128824138,
    // Mesh non-orthogonality Max: 0 average: 0, Max skewness = 3.700823599928509e-14
    // (round-off: the mesh is orthogonal).
    const auto report = checkQuality(*OpenFoamMesh::read(fixture("damBreak/constant/polyMesh")));
    EXPECT_TRUE(report.errors.empty());
    EXPECT_NEAR(report.totalVolume, 0.004962599128824138, checkMeshDigits * 0.004962599128824138);
    EXPECT_NEAR(report.maxAspectRatio, 2.350932703541918, checkMeshDigits);
    EXPECT_NEAR(report.maxNonOrthogonality, 0.0, roundOffAngle);
    EXPECT_NEAR(report.averageNonOrthogonality, 0.0, roundOffAngle);
    EXPECT_LT(report.maxSkewness, 1e-12);
}

TEST(MeshQuality, SkewedBlocksFiguresMatchCheckMeshOnWarpedFaces) {
    // checkMesh: Max aspect ratio = 2.958626178241279, Total volume = 2.142916666666667,
    // Mesh non-orthogonality Max: 21.80019554200269 average: 16.96081603549253,
    // Max skewness = 0.5961383118185708. This mesh has warped faces; MeshGeometry
    // weights their triangles' centres by area magnitudes, as checkMesh does.
    const auto report = checkQuality(*OpenFoamMesh::read(fixture("skewedBlocks/constant/polyMesh")));
    EXPECT_TRUE(report.errors.empty());
    EXPECT_NEAR(report.totalVolume, 2.142916666666667, 1e-14);
    EXPECT_NEAR(report.maxAspectRatio, 2.958626178241279, checkMeshDigits);
    EXPECT_NEAR(report.maxNonOrthogonality, 21.80019554200269, checkMeshDigits);
    EXPECT_NEAR(report.averageNonOrthogonality, 16.96081603549253, checkMeshDigits);
    EXPECT_NEAR(report.maxSkewness, 0.5961383118185708, checkMeshDigits);
}

TEST(MeshQuality, OpenCellAndOpenBoundaryAreReported) {
    // A unit cube without its top face.
    const PolyMesh mesh =
        oneCell({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
                {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}});
    const auto report = checkQuality(mesh);
    EXPECT_TRUE(hasError(report, "cell 0 is open")) << report.errors.front();
    EXPECT_TRUE(hasError(report, "the boundary is open"));
}

TEST(MeshQuality, UnusedPointAndZeroAreaFaceAreReported) {
    // A unit cube plus a point no face uses, and a degenerate (zero-area) face on it.
    const PolyMesh mesh = oneCell({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1},
                             {5, 5, 5}},
                            {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}});
    EXPECT_TRUE(hasError(checkQuality(mesh), "point 8 is used by no face"));
    const PolyMesh flat = oneCell({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 1, 2}, {0, 2, 1}});
    const auto report = checkQuality(flat);
    EXPECT_TRUE(hasError(report, "face 0 has zero area"));
    EXPECT_TRUE(hasError(report, "cell 0 has zero volume"));
}

TEST(MeshQuality, BoundaryFacesBehindTheCellCentreAreAnErrorNamingTheWorst) {
    // The dart's centre lies beyond its boundary faces C-D and D-A (DartMesh.hpp).
    const auto report = checkQuality(dartCell());
    EXPECT_EQ(report.nNonPositiveNormalDistance, 2);
    EXPECT_TRUE(hasError(report, "2 face(s) with a cell centre on or beyond the face plane (n.d <= 0"));
    EXPECT_TRUE(hasError(report, "face 0 at (1, 1.5, 0.5) (patch walls): n.d = -0.188202 from the centre of cell 0 at "
                                 "(1.57917, 1, 0.5)"));
    EXPECT_TRUE(hasError(report, "face 1 at (1, 0.5, 0.5) (patch walls)"));
    std::ostringstream out;
    printQuality(report, out);
    EXPECT_NE(out.str().find("faces with n.d <= 0: 2"), std::string::npos) << out.str();
    EXPECT_NE(out.str().find("Mesh has 1 error(s)"), std::string::npos) << out.str();
}

TEST(MeshQuality, InternalFacesBehindACellCentreAreAnError) {
    const auto report = checkQuality(dartPair());
    EXPECT_EQ(report.nNonPositiveNormalDistance, 2);
    EXPECT_TRUE(hasError(report, "face 0 at (1, 1.5, 0.5) (internal): n.d = -0.188202 from the centre of cell 0"));
    // A convex neighbourhood is fine: the dart with its reflex point pulled in.
    const auto convexEnough = checkQuality(dartPair(1.2));
    EXPECT_EQ(convexEnough.nNonPositiveNormalDistance, 0);
    EXPECT_TRUE(convexEnough.errors.empty()) << convexEnough.errors.front();
}

TEST(MeshQuality, FixturesHaveNoFaceBehindACellCentre) {
    for (const char* name : {"smallPolyMesh", "damBreak", "skewedBlocks"}) {
        SCOPED_TRACE(name);
        const auto report = checkQuality(*OpenFoamMesh::read(fixture(std::string(name) + "/constant/polyMesh")));
        EXPECT_EQ(report.nNonPositiveNormalDistance, 0);
    }
}

}  // namespace
}  // namespace numels::mesh::test
