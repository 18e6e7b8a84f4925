// The dam break with an obstacle (cases/damBreakObstacle: OpenFOAM's damBreak
// tutorial, 2 268 cells, open top), shortened to the first impact on the
// obstacle, run twice on the identical mesh: built by the `block` mesh source
// from the tutorial's five blocks, and read by the `openfoam` mesh source from
// blockMesh's own output (tests/fixtures/mesh/damBreak). Asserted: no water
// leaves through the open top and the volume is conserved, alpha stays
// bounded, the surge front has reached the obstacle as Martin & Moyce's front
// says it must, and the two runs agree.
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace numels::verification {
namespace {

// The obstacle's left face [m] (tests/verification/data/koshizuka1995_dambreak_obstacle_geometry.csv).
constexpr double obstacleLeft = 0.292;
// t = 0.15 s is T = t sqrt(2 g / a) = 1.74 for a = 0.146 m: Martin & Moyce's
// front is at Z = z / a > 2.2 by then, past the obstacle at Z = 2.
constexpr double endTime = 0.15;

struct Result {
    std::vector<double> alpha;
    std::vector<Vec3> U;
    std::vector<double> front;  ///< the floor front after each step
    double volumeChange = 0, minAlpha = 1, maxAlpha = 0;
    Index nCells = 0;
};

// The largest x of a floor-row cell centre with alpha >= 0.5.
double floorFront(const algorithm::TwoPhaseFlow& s, const mesh::PolyMesh& mesh) {
    const auto& C = mesh.geometry().C;
    double yFloor = 1e300, front = 0;
    for (Index c = 0; c < mesh.nCells(); ++c) yFloor = std::min(yFloor, C[c].y());
    for (Index c = 0; c < mesh.nCells(); ++c)
        if (C[c].y() < yFloor + 1e-9 && s.alpha()[c] >= 0.5) front = std::max(front, C[c].x());
    return front;
}

Result run(const std::vector<std::string>& meshOverride) {
    std::vector<std::string> overrides{"output.fields=[]", "output.functions=[]",
                                       "time.endTime=" + exactNumber(endTime)};
    overrides.insert(overrides.end(), meshOverride.begin(), meshOverride.end());
    TwoPhaseRun r("damBreakObstacle", overrides);
    Result out;
    while (r.loop->step()) {
        out.front.push_back(floorFront(*r.solver, *r.mesh));
        out.volumeChange = std::max(out.volumeChange, std::abs(r.solver->waterVolume() / r.solver->initialWaterVolume() - 1));
        out.minAlpha = std::min(out.minAlpha, r.solver->minAlpha());
        out.maxAlpha = std::max(out.maxAlpha, r.solver->maxAlpha());
    }
    out.nCells = r.mesh->nCells();
    for (Index c = 0; c < r.mesh->nCells(); ++c) {
        out.alpha.push_back(r.solver->alpha()[c]);
        out.U.push_back(r.solver->U()[c]);
    }
    return out;
}

TEST(DamBreakObstacle, VolumeBoundsAndBlockMeshAgainstOpenFoamMesh) {
    const Result block = run({});
    const Result foam = run({std::string(R"(mesh={"type":"openfoam","path":")") + NUMELS_SOURCE_DIR +
                             R"(/tests/fixtures/mesh/damBreak/constant/polyMesh"})"});
    ASSERT_EQ(block.nCells, 2268);
    ASSERT_EQ(foam.nCells, block.nCells);

    for (const Result* r : {&block, &foam}) {
        // The open top lets air in and out; no water reaches it by t = 0.15 s,
        // so sum(alpha V) changes only by the alpha solver's tolerance (1e-8).
        EXPECT_LT(r->volumeChange, 1e-8);
        EXPECT_GE(r->minAlpha, -1e-6);
        EXPECT_LE(r->maxAlpha, 1.0 + 1e-6);
        // The last floor cell before the obstacle is filled (its centre is half a cell short).
        EXPECT_GT(r->front.back(), obstacleLeft - 0.0127);
    }

    // The same cells in the same order. The fixture's points have 10
    // significant digits (blockMesh writes them so): the two meshes differ by
    // up to 1e-10 m, about 1e-8 of a cell. The air near the moving surface
    // amplifies that difference (about threefold a step from the seventh
    // step; see cases/damBreakObstacle/README.md), so by t = 0.15 s the runs
    // agree in the water only to within the flow's own sensitivity: the
    // fronts within two cells (measured 0.0127 m), the volume to round-off.
    ASSERT_EQ(block.front.size(), foam.front.size());
    EXPECT_NEAR(block.front.back(), foam.front.back(), 0.025);
    EXPECT_NEAR(block.volumeChange, foam.volumeChange, 1e-12);
    double dAlpha = 0, dUWater = 0, dU = 0, maxU = 0;
    for (Index c = 0; c < block.nCells; ++c) {
        dAlpha = std::max(dAlpha, std::abs(block.alpha[c] - foam.alpha[c]));
        dU = std::max(dU, (block.U[c] - foam.U[c]).norm());
        if (block.alpha[c] > 0.99 && foam.alpha[c] > 0.99) dUWater = std::max(dUWater, (block.U[c] - foam.U[c]).norm());
        maxU = std::max(maxU, block.U[c].norm());
    }
    RecordProperty("maxAlphaDifference", std::to_string(dAlpha));
    RecordProperty("maxUDifferenceRelative", std::to_string(dU / maxU));
    RecordProperty("maxUDifferenceInWaterRelative", std::to_string(dUWater / maxU));
}

// Before the air amplifies the 1e-10 m difference of the two meshes, the
// runs are the same: the first five steps, U to 1e-6 of max |U|.
TEST(DamBreakObstacle, BlockMeshAndOpenFoamMeshRunTheSameFirstSteps) {
    auto firstSteps = [](const std::vector<std::string>& meshOverride) {
        std::vector<std::string> overrides{"output.fields=[]", "output.functions=[]"};
        overrides.insert(overrides.end(), meshOverride.begin(), meshOverride.end());
        TwoPhaseRun r("damBreakObstacle", overrides);
        for (int i = 0; i < 5; ++i) r.loop->step();
        return std::vector<Vec3>(r.solver->U().values().begin(), r.solver->U().values().end());
    };
    const auto block = firstSteps({});
    const auto foam = firstSteps({std::string(R"(mesh={"type":"openfoam","path":")") + NUMELS_SOURCE_DIR +
                                  R"(/tests/fixtures/mesh/damBreak/constant/polyMesh"})"});
    ASSERT_EQ(block.size(), foam.size());
    double dU = 0, maxU = 0;
    for (std::size_t c = 0; c < block.size(); ++c) {
        dU = std::max(dU, (block[c] - foam[c]).norm());
        maxU = std::max(maxU, block[c].norm());
    }
    EXPECT_LT(dU, 1e-6 * maxU);
}

}  // namespace
}  // namespace numels::verification
