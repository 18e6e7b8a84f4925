// A column of water carried at u = 1 m/s along x through a channel
// (cases/obliqueStep with the velocity along x and no water coming in):
// phaseVolume stays at the column's volume to round-off, the flux-form
// update conserving it, and interfaceFront moves at the velocity.
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace numels::verification {
namespace {

std::vector<std::vector<double>> historyRows(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::stringstream cells(line);
        for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
        rows.push_back(row);
    }
    return rows;
}

TEST(TranslatingColumn, PhaseVolumeIsConservedAndTheFrontMovesAtTheVelocity) {
    // 100 x 4 cells on the unit square, h = 0.01; water in 0.1 <= x <= 0.3, for 0.4 s at Co = 0.5.
    AlphaRun r("obliqueStep",
               {"mesh.blocks.0.cells=[100,4,1]", R"(physics.velocity={"type":"uniform","speed":1,"angle":0})",
                R"(initial.alpha={"value":0,"regions":[{"type":"box","min":[0.1,-1,-1],"max":[0.3,2,2],"value":1}]})",
                R"(boundary.inletLeft.alpha={"type":"fixedValue","value":0})", "time.endTime=0.4",
                "time.writeInterval=0.4",
                R"(output.functions=[{"type":"phaseVolume","name":"water"},{"type":"interfaceFront","name":"front"}])"});
    r.loop->run();
    const auto water = historyRows(r.outputDir / "history" / "water.csv");
    const auto front = historyRows(r.outputDir / "history" / "front.csv");
    ASSERT_GT(water.size(), 50u);
    ASSERT_EQ(front.size(), water.size());
    EXPECT_NEAR(water[0][1], 0.2 * 1 * 0.01, 1e-15);  // the box's exact fractions
    double worstChange = 0;
    for (const auto& row : water) worstChange = std::max(worstChange, std::abs(row[2]));
    EXPECT_LT(worstChange, 1e-12);  // measured 1.3e-15

    // The front against 0.3 + u t, and its speed by least squares over the run.
    double worstLag = 0, st = 0, sf = 0, stt = 0, stf = 0;
    for (const auto& row : front) {
        const double t = row[0], s = row[1];
        worstLag = std::max(worstLag, std::abs(s - (0.3 + t)));
        st += t;
        sf += s;
        stt += t * t;
        stf += t * s;
    }
    const double n = static_cast<double>(front.size());
    const double speed = (n * stf - st * sf) / (n * stt - st * st);
    EXPECT_NEAR(speed, 1.0, 0.01);     // measured 1.0023 (86 steps)
    EXPECT_LT(worstLag, 0.5 * 0.01);  // half a cell; measured 0.17 of a cell
}

}  // namespace
}  // namespace numels::verification
