// cases/rayleighTaylor on W/dx = 32 (32 x 128 cells) to t* = 5, the whole
// reference range: bubble and spike tips against He et al. (1999), the
// heavy fluid's volume conserved and alpha bounded. RayleighTaylorRuns.hpp
// says how the tips are measured; the finer grids are in
// RayleighTaylorLongTest.cpp (label long).
#include "RayleighTaylorRuns.hpp"
#include "Record.hpp"

#include <gtest/gtest.h>

namespace numels::verification {
namespace {

using namespace rayleighTaylor;

TEST(RayleighTaylor, TipsAgainstHeEtAlOnThirtyTwoCellsAWidth) {
    const TipErrors e = runAndCompare(32, 5.0);
    EXPECT_EQ(e.points, 32u);  // every reference point up to t* = 4.99
    recordMeasure("Rayleigh-Taylor W/dx = 32: bubble tip RMS error / W", e.bubbleRms, "<", 0.03,
                  "He et al. 1999 (digitised LBM); the reference is good to about 0.04-0.08 W");
    recordMeasure("Rayleigh-Taylor W/dx = 32: spike tip RMS error / W", e.spikeRms, "<", 0.08,
                  "the reference's uncertainty; the spike lags on this coarse grid");
    recordMeasure("Rayleigh-Taylor W/dx = 32: largest heavy-fluid volume change", e.heavyVolumeChange, "<", 1e-10,
                  "the closed, periodic box");
    recordCurve("rayleighTaylorTips", "bubble, W/dx = 32", e.tStar, e.bubble);
    recordCurve("rayleighTaylorTips", "spike, W/dx = 32", e.tStar, e.spike);
    const auto ref = ReferenceTable::read(referenceDataDir() / "he1999_rayleigh_taylor_tip_positions.csv");
    recordCurve("rayleighTaylorTips", "He et al. 1999, bubble", ref.column("t_star"), ref.column("y_bubble"),
                CurveKind::reference);
    recordCurve("rayleighTaylorTips", "He et al. 1999, spike", ref.column("t_star"), ref.column("y_spike"),
                CurveKind::reference);
    RecordProperty("bubbleWorst", std::to_string(e.bubbleWorst));
    RecordProperty("spikeWorst", std::to_string(e.spikeWorst));
    RecordProperty("seconds", std::to_string(e.seconds));
    EXPECT_LT(e.bubbleRms, 0.03);
    EXPECT_LT(e.spikeRms, 0.08);
    EXPECT_LT(e.heavyVolumeChange, 1e-10);
    EXPECT_GE(e.minAlpha, -1e-6);
    EXPECT_LE(e.maxAlpha, 1 + 1e-6);
}

}  // namespace
}  // namespace numels::verification
