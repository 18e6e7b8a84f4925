// cases/dtc: the DTC container ship on snappyHexMesh's grid (the OpenFOAM
// DTCHull tutorial reduced to 3 of its 6 refinements, 316 650 cells, made
// by etc/dtc-mesh.sh when cases/dtc/constant/polyMesh is missing; that
// needs OpenFOAM, etc/install-openfoam.sh). The `openfoam` source reads its
// polyhedra and its 70-degree faces, and five steps of the towed hull run
// with CICSAM alpha in bounds (without the bounding limiter of the alpha
// flux, AlphaFluxLimiter.hpp, it left [0, 1] by 6.6e-2 within five steps,
// HRIC by 3.1e-2; upwind stayed within 4e-8) and the water kept; at t = 0
// the hull's pressure force is the buoyancy of its faceted
// volume (the hydrostatics function's, mirrored): 2.0e-3 apart here, where
// the hull mesher's grid of the Wigley hull gives 2e-5 (WigleyTest.cpp).
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace numels::verification {
namespace {

TEST(Dtc, SnappyHexMeshGridOfARealHullRunsWithCicsamBounded) {
    const auto polyMesh = casesDir() / "dtc" / "constant" / "polyMesh";
    if (!std::filesystem::exists(polyMesh / "faces")) {
        const std::string script = (casesDir().parent_path() / "etc" / "dtc-mesh.sh").string();
        ASSERT_EQ(std::system(("bash " + script).c_str()), 0) << "etc/dtc-mesh.sh failed (OpenFOAM installed?)";
    }
    TwoPhaseRun run("dtc", {"time.endTime=0.003", "output.progressInterval=0"});
    // snappyHexMesh's grid: polyhedra beside hexahedra, faces past 60 degrees.
    Index polyhedra = 0;
    for (Index c = 0; c < run.mesh->nCells(); ++c) polyhedra += run.mesh->cellFaces()[c].size() != 6;
    EXPECT_GT(polyhedra, 1000);
    run.loop->run();
    EXPECT_EQ(run.loop->steps(), 5);
    const auto bounds = twoPhaseBounds(run.outputDir);
    std::printf("%d polyhedra of %d cells; alpha [%.3g, 1%+.3g], volume change %.3g\n", static_cast<int>(polyhedra),
                static_cast<int>(run.mesh->nCells()), bounds.minAlpha, bounds.maxAlpha - 1, bounds.volumeChange);
    EXPECT_GE(bounds.minAlpha, -1e-6);
    EXPECT_LE(bounds.maxAlpha, 1 + 1e-6);
    EXPECT_LT(std::abs(bounds.volumeChange), 1e-6);
    const auto forces = ReferenceTable::read(run.outputDir / "history" / "resistance.csv");
    const auto hydrostatics = ReferenceTable::read(run.outputDir / "history" / "hydrostatics.csv");
    const double buoyancy = 998.2 * 9.81 * 0.5 * hydrostatics.column("volume [m3]").front();
    std::printf("F_z(0) %.2f N, rho g V/2 %.2f N\n", forces.column("F_z [N]").front(), buoyancy);
    EXPECT_NEAR(forces.column("F_z [N]").front() / buoyancy, 1.0, 5e-3);  // measured 2.0e-3
}

}  // namespace
}  // namespace numels::verification
