// cases/rayleighTaylor on W/dx = 64 (label long): the tips against He et al.
// (1999) over the whole reference range, t* <= 5, as RayleighTaylorTest.cpp
// does on 32. p_rgh by pcg: with cholmod this grid stops at step 30 on a
// pressure matrix that is not positive definite (cases/rayleighTaylor/README.md).
#include "RayleighTaylorRuns.hpp"
#include "Record.hpp"

#include <gtest/gtest.h>

namespace numels::verification {
namespace {

using namespace rayleighTaylor;

void expectTips(int n, double bubbleTolerance, double spikeTolerance) {
    const TipErrors e = runAndCompare(n, 5.0, {R"(solvers.p_rgh={"type":"pcg","tolerance":1e-10})"});
    const std::string grid = "W/dx = " + std::to_string(n);
    EXPECT_EQ(e.points, 32u);
    recordMeasure("Rayleigh-Taylor " + grid + ": bubble tip RMS error / W", e.bubbleRms, "<", bubbleTolerance,
                  "He et al. 1999 (digitised LBM); the reference is good to about 0.04-0.08 W");
    recordMeasure("Rayleigh-Taylor " + grid + ": spike tip RMS error / W", e.spikeRms, "<", spikeTolerance,
                  "the reference's uncertainty; the spike still lags a little on this grid");
    recordCurve("rayleighTaylorTips", "bubble, " + grid, e.tStar, e.bubble);
    recordCurve("rayleighTaylorTips", "spike, " + grid, e.tStar, e.spike);
    testing::Test::RecordProperty("bubbleWorst", std::to_string(e.bubbleWorst));
    testing::Test::RecordProperty("spikeWorst", std::to_string(e.spikeWorst));
    testing::Test::RecordProperty("seconds", std::to_string(e.seconds));
    EXPECT_LT(e.bubbleRms, bubbleTolerance);
    EXPECT_LT(e.spikeRms, spikeTolerance);
    EXPECT_LT(e.heavyVolumeChange, 1e-10);
    // CICSAM's implicit iteration stops at its 50 iterations in most steps on
    // this grid, and alpha leaves [0, 1] by up to 5e-6 (README).
    EXPECT_GE(e.minAlpha, -1e-5);
    EXPECT_LE(e.maxAlpha, 1 + 1e-5);
}

// Measured: 0.0041 and 0.041.
TEST(RayleighTaylorLong, TipsAgainstHeEtAlOnSixtyFourCellsAWidth) { expectTips(64, 0.02, 0.06); }

}  // namespace
}  // namespace numels::verification
