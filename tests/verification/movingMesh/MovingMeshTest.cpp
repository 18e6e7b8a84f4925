// The body-attached mesh (motion/MeshMotion.hpp) on the still-water tank of
// cases/stillWater (1 m x 1 m, half full, 20 x 20 cells), every solve at
// 1e-12:
//   * towed at a constant 1 m/s with its water moving along (U = (1, 0, 0)
//     inertial): nothing moves relative to the tank, U stays (1, 0, 0) and
//     alpha as it was, to 1e-9 (Galilean invariance, exact here since the
//     relative flux is zero), with noSlip walls and with slip walls, whose
//     normal velocity is the grid's;
//   * full of water and heaving, swaying and turning in its plane (yaw; sines
//     of 2 cm and 4°):
//     the space conservation law of the rigid grid flux keeps alpha at 1 in
//     every cell to 1e-9 and the water volume to 1e-12, as the mesh turns;
//   * a uniform stream through it (cases/freeStream) stays uniform
//     (inertially) while the mesh turns: the old level turned into the new
//     axes is exact;
//   * the same motion applied to the half-full tank changes nothing when its
//     amplitudes are zero: a `prescribed` motion at rest is the fixed mesh,
//     to the bit;
//   * the fields a moving mesh writes are where the mesh is: the .vtu's points
//     placed, U in inertial components (what ParaView shows of the stream).
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace numels::verification {
namespace {

const std::vector<std::string> tight{R"(solvers.p_rgh={"type":"pcg","preconditioner":"DIC","tolerance":1e-12})",
                                     R"(solvers.U={"type":"bicgstab","tolerance":1e-12})",
                                     R"(solvers.alpha={"tolerance":1e-12,"maxIterations":100})",
                                     "output.functions=[]", "time.writeInterval=10"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

TEST(MovingMesh, TowedTankCarriesItsStillWaterAlong) {
    TwoPhaseRun run("stillWater",
                    with(tight, {R"(motion={"type":"prescribed","centre":[0.5,0.5,0],"surge":{"type":"constantVelocity","velocity":1}})",
                                 R"(initial.U={"value":[1,0,0]})", "time.endTime=0.2"}));
    const std::vector<double> alpha0(run.solver->alpha().values().begin(), run.solver->alpha().values().end());
    run.run();
    EXPECT_GT(run.loop->steps(), 20);
    double dU = 0, dAlpha = 0;
    for (Index c = 0; c < run.mesh->nCells(); ++c) {
        dU = std::max(dU, (run.solver->U()[c] - Vec3(1, 0, 0)).norm());
        dAlpha = std::max(dAlpha, std::abs(run.solver->alpha()[c] - alpha0[c]));
    }
    EXPECT_LT(dU, 1e-9);
    EXPECT_LT(dAlpha, 1e-9);
}

TEST(MovingMesh, TowedTankWithSlipWallsCarriesItsStillWaterAlong) {
    // Slip walls on a moving mesh take the grid's normal velocity: the ends
    // the tank is towed against push the water along with no flux through
    // them (before, slip was refused on a moving mesh).
    TwoPhaseRun run("stillWater",
                    with(tight, {R"(motion={"type":"prescribed","centre":[0.5,0.5,0],"surge":{"type":"constantVelocity","velocity":1}})",
                                 R"(initial.U={"value":[1,0,0]})", "time.endTime=0.2", R"(boundary.walls.U="slip")"}));
    run.run();
    EXPECT_GT(run.loop->steps(), 20);
    double dU = 0;
    for (Index c = 0; c < run.mesh->nCells(); ++c) dU = std::max(dU, (run.solver->U()[c] - Vec3(1, 0, 0)).norm());
    EXPECT_LT(dU, 1e-9);
}

TEST(MovingMesh, FullTankHeavingSwayingAndTurningKeepsAlphaAtOne) {
    TwoPhaseRun run(
        "stillWater",
        with(tight, {R"(initial.alpha={"value":1})",
                     R"(motion={"type":"prescribed","centre":[0.5,0.5,0],"heave":{"type":"sine","amplitude":0.02,"period":0.5,"phase":90},"sway":{"type":"sine","amplitude":0.02,"period":0.7,"phase":90},"yaw":{"type":"sine","amplitude":4,"period":0.6,"phase":90}})",
                     "time.endTime=0.3"}));
    run.run();
    EXPECT_GT(run.loop->steps(), 20);
    double dAlpha = 0, maxU = 0;
    for (Index c = 0; c < run.mesh->nCells(); ++c) {
        dAlpha = std::max(dAlpha, std::abs(run.solver->alpha()[c] - 1.0));
        maxU = std::max(maxU, run.solver->U()[c].norm());
    }
    EXPECT_LT(dAlpha, 1e-9);
    EXPECT_LT(std::abs(run.solver->waterVolume() / run.solver->initialWaterVolume() - 1.0), 1e-12);
    EXPECT_GT(maxU, 1e-3) << "the walls move the water";
}

// cases/freeStream: a uniform stream (1, 0.5) m/s of water through a box, every wall an
// inflow or outflow of that velocity (inertial), while the mesh sways, heaves
// and turns in its plane: the inertial velocity stays the stream's in every
// cell to 1e-10, the turning of the mesh's axes being exact.
TEST(MovingMesh, UniformStreamStaysUniformOnATurningMesh) {
    TwoPhaseRun run("freeStream", {"time.endTime=0.3", "time.writeInterval=10"});
    run.run();
    EXPECT_GT(run.loop->steps(), 20);
    const Mat3 R = run.solver->placement().state.rotation();
    EXPECT_GT(std::abs(R(0, 1)), 1e-3) << "the mesh has turned";
    double dU = 0;
    double dAlpha = 0;
    for (Index c = 0; c < run.mesh->nCells(); ++c) {
        dU = std::max(dU, (R * run.solver->U()[c] - Vec3(1, 0.5, 0)).norm());
        dAlpha = std::max(dAlpha, std::abs(run.solver->alpha()[c] - 1.0));
    }
    EXPECT_LT(dU, 1e-10);
    EXPECT_LT(dAlpha, 1e-10);
}

// An appended raw array of a .vtu that VtkWriter wrote (UInt64 headers, Float64 values).
std::vector<double> vtuArray(const std::string& xml, const std::string& name) {
    const auto at = xml.find("Name=\"" + name + "\"");
    if (at == std::string::npos) return {};
    const auto offset = std::stoull(xml.substr(xml.find("offset=\"", at) + 8));
    const auto data = xml.find('_', xml.find("<AppendedData")) + 1 + offset;
    std::uint64_t bytes = 0;
    std::memcpy(&bytes, xml.data() + data, sizeof bytes);
    std::vector<double> values(bytes / sizeof(double));
    std::memcpy(values.data(), xml.data() + data + sizeof bytes, bytes);
    return values;
}

TEST(MovingMesh, WrittenFieldsAreWhereTheMeshIs) {
    TwoPhaseRun run("freeStream", {"time.endTime=0.3", "time.writeInterval=0.3"});
    run.loop->run();
    std::ifstream in(run.outputDir / "vtk" / "case_000001.vtu", std::ios::binary);
    const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto points = vtuArray(xml, "Points"), U = vtuArray(xml, "U");
    ASSERT_EQ(points.size(), 3 * run.mesh->points().size());
    ASSERT_EQ(U.size(), 3 * static_cast<std::size_t>(run.mesh->nCells()));
    const auto& placement = run.solver->placement();
    EXPECT_GT((placement.toInertialPoint(run.mesh->points()[0]) - run.mesh->points()[0]).norm(), 1e-3)
        << "the mesh has moved";
    double dx = 0, dU = 0;
    for (std::size_t i = 0; i < run.mesh->points().size(); ++i) {
        const Vec3 written(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
        dx = std::max(dx, (written - placement.toInertialPoint(run.mesh->points()[i])).norm());
    }
    for (std::size_t c = 0; 3 * c < U.size(); ++c)
        dU = std::max(dU, (Vec3(U[3 * c], U[3 * c + 1], U[3 * c + 2]) - Vec3(1, 0.5, 0)).norm());
    EXPECT_LT(dx, 1e-14);
    EXPECT_LT(dU, 1e-10) << "the inertial stream";
}

// A full tank whose walls already move at t = 0 (a sway and a roll from zero
// phase) in water at rest: the start-up projection makes the first flux
// match the walls, so alpha stays at 1 to 1e-9 (2e-3 off without it).
TEST(MovingMesh, WallsMovingAtTheStartKeepAFullTankFull) {
    TwoPhaseRun run(
        "stillWater",
        with(tight, {R"(initial.alpha={"value":1})",
                     R"(motion={"type":"prescribed","centre":[0.5,0.5,0],"sway":{"type":"sine","amplitude":0.02,"period":0.7},"yaw":{"type":"sine","amplitude":4,"period":0.6}})",
                     "time.endTime=0.1"}));
    run.run();
    double dAlpha = 0;
    for (Index c = 0; c < run.mesh->nCells(); ++c) dAlpha = std::max(dAlpha, std::abs(run.solver->alpha()[c] - 1.0));
    EXPECT_LT(dAlpha, 1e-9);
}

TEST(MovingMesh, PrescribedMotionAtRestIsTheFixedMesh) {
    const std::vector<std::string> set = with(tight, {"time.endTime=0.05"});
    TwoPhaseRun fixed("stillWater", set);
    TwoPhaseRun atRest("stillWater",
                       with(set, {R"(motion={"type":"prescribed","heave":{"type":"sine","amplitude":0,"period":1}})"}));
    fixed.run();
    atRest.run();
    const auto& a = fixed.solver->alpha().values();
    const auto& b = atRest.solver->alpha().values();
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
    double dU = 0;
    for (Index c = 0; c < fixed.mesh->nCells(); ++c) dU = std::max(dU, (fixed.solver->U()[c] - atRest.solver->U()[c]).norm());
    EXPECT_EQ(dU, 0.0);
}

}  // namespace
}  // namespace numels::verification
