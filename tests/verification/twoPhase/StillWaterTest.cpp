// Still water in a closed tank (cases/stillWater): water below y = 0.5, air
// above, at rest under gravity with a density ratio of 828. The balanced-force
// p_rgh projection must keep it at rest to round-off and give the hydrostatic
// pressure exactly, on the square mesh and on meshes that are not orthogonal:
// a tank skewed by 30 degrees (horizontal layers, slanted sides) and the
// sinusoidally distorted mesh of the distorted cavity, whose line y = 0.5
// stays straight. The issue's bar is max |U| < 1e-6 m/s after 2 s and the
// bottom pressure within 0.1 %; measured, |U| stays below 1e-10 m/s and p
// matches to 1e-9 relative.
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace numels::verification {
namespace {

constexpr double g = 9.81, rhoWater = 998.2, rhoAir = 1.205, level = 0.5;

struct StillWaterResult {
    double maxSpeed;           ///< the largest |U| anywhere at any step [m/s]
    double pressureError;      ///< max |p - p_exact| / (rho_water g level) over the cells, up to a constant
    double volumeChange;       ///< relative change of the water volume
    double minAlpha, maxAlpha;
};

// p up to a constant: zero on the water level.
double exactPressure(double y) { return y < level ? rhoWater * g * (level - y) : rhoAir * g * (level - y); }

StillWaterResult runStillWater(const std::vector<std::string>& overrides) {
    TwoPhaseRun r("stillWater", overrides);
    double maxSpeed = 0;
    while (r.loop->step())
        for (const Vec3& u : r.solver->U().values()) maxSpeed = std::max(maxSpeed, u.norm());
    const auto& mesh = *r.mesh;
    const auto& p = r.solver->p();
    // The level of p is the reference cell's (solvers.pRefPoint): compare up to the offset of cell 0.
    const double offset = p[0] - exactPressure(mesh.geometry().C[0].y());
    double error = 0;
    for (Index c = 0; c < mesh.nCells(); ++c)
        error = std::max(error, std::abs(p[c] - exactPressure(mesh.geometry().C[c].y()) - offset));
    return {maxSpeed, error / (rhoWater * g * level),
            (r.solver->waterVolume() - r.solver->initialWaterVolume()) / r.solver->initialWaterVolume(),
            r.solver->minAlpha(), r.solver->maxAlpha()};
}

void expectStill(const StillWaterResult& s) {
    std::printf("max |U| %.3g m/s, pressure error %.3g, volume %.3g, alpha [%.3g, 1%+.3g]\n", s.maxSpeed, s.pressureError,
                s.volumeChange, s.minAlpha, s.maxAlpha - 1);
    EXPECT_LT(s.maxSpeed, 1e-10);
    EXPECT_LT(s.pressureError, 1e-9);
    EXPECT_LT(std::abs(s.volumeChange), 1e-12);
    EXPECT_GE(s.minAlpha, -1e-12);
    EXPECT_LE(s.maxAlpha, 1.0 + 1e-12);
}

TEST(StillWater, StaysStillWithHydrostaticPressure) {
    const auto s = runStillWater({});
    RecordProperty("maxSpeed", std::to_string(s.maxSpeed));
    expectStill(s);
}

TEST(StillWater, SkewedTankStaysStill) {
    // The sides lean by 30 degrees; layers stay horizontal, so the water level lies on faces.
    const double t = std::tan(M_PI / 6);
    char vertices[512];
    std::snprintf(vertices, sizeof(vertices),
                  "mesh.blocks.0={\"vertices\": [[0,0,0],[1,0,0],[%.17g,1,0],[%.17g,1,0],[0,0,0.05],[1,0,0.05],"
                  "[%.17g,1,0.05],[%.17g,1,0.05]], \"cells\": [20, 20, 1], \"patches\": {\"x-\": \"walls\", "
                  "\"x+\": \"walls\", \"y-\": \"walls\", \"y+\": \"walls\", \"z-\": \"frontAndBack\", \"z+\": "
                  "\"frontAndBack\"}}",
                  1 + t, t, 1 + t, t);
    char point[96];
    std::snprintf(point, sizeof(point), "solvers.pRefPoint=[%.17g, 0.975, 0.025]", 0.5 + 0.975 * t);
    const auto s = runStillWater({vertices, point});
    expectStill(s);
}

TEST(StillWater, DistortedTankStaysStill) {
    const auto s = runStillWater({"mesh.displacement={\"type\": \"sinusoidal\", \"amplitude\": 0.08}"});
    expectStill(s);
}

}  // namespace
}  // namespace numels::verification

namespace numels::verification {
namespace {

// The forces function object on a two-phase run: the walls of the closed
// tank carry the weight of its water and air, sum_f p_f S_f = -(rho_w + rho_a) g
// (0.5 m x 1 m x 0.05 m) along y, from p's boundary values (p_rgh + rho gh on
// the faces), with no net x force and no shear at rest.
TEST(StillWater, WallsCarryTheWeightOfWaterAndAir) {
    TwoPhaseRun r("stillWater", {"time.endTime=0.05", "output.fields=[]",
                                 R"(output.functions=[{"type": "forces", "name": "tank", "patches": ["walls"],
                                    "centreOfRotation": [0.5, 0, 0.025]}])"});
    r.loop->run();  // as `numels run` does: function objects write their histories
    const auto forces = ReferenceTable::read(r.outputDir / "history" / "tank.csv");
    auto last = [&](const std::string& column) { return forces.column(column).back(); };
    const double weight = (rhoWater + rhoAir) * g * 0.5 * 1.0 * 0.05;
    EXPECT_NEAR(last("Fp_y [N]"), -weight, 1e-10 * weight);
    EXPECT_LT(std::abs(last("Fp_x [N]")), 1e-10 * weight);
    EXPECT_LT(std::abs(last("Fv_y [N]")), 1e-10 * weight);
}

}  // namespace
}  // namespace numels::verification
