// cases/sloshing on 80 x 60 cells (1.25 cm, label long): the period and the
// decay as SloshingTest.cpp measures them on 40 x 30, to show how they move
// with the grid: the period error halves, and the extremes scatter by less
// than 2 % (so the viscous decay, 0.2 % a period, is still not resolved).
#include "Record.hpp"
#include "SloshingRuns.hpp"

#include <gtest/gtest.h>

namespace numels::verification {
namespace {

using namespace sloshing;

TEST(SloshingLong, FirstModePeriodAndDecayOnTheFineMesh) {
    TwoPhaseRun r("sloshing", {"mesh.blocks.0.cells=[80,60,1]", "output.fields=[]",
                               R"(output.functions.0.points=[[0.00625,0.5,0.0125],[0.99375,0.5,0.0125]])"});
    r.loop->run();  // with the function objects
    const ModeHistory history = readGauges(r.outputDir);
    const ModeFit fit = fitMode(history);
    const double exactPeriod = 2 * std::numbers::pi / linearOmega();
    const double periodError = (fit.period - exactPeriod) / exactPeriod;
    const double decrement = fit.decayRate * fit.period;
    EXPECT_EQ(fit.crossings.size(), 6u);
    recordMeasure("sloshing 80 x 60: |period error| against omega^2 = g k tanh kh", std::abs(periodError), "<", 0.01,
                  "half the issue's bar");
    double worstPeak = 0;
    for (double peak : fit.peakHeights) worstPeak = std::max(worstPeak, std::abs(peak / fit.peakHeights.front() - 1));
    recordMeasure("sloshing 80 x 60: largest |extreme / initial amplitude - 1|", worstPeak, "<", 0.03,
                  "the extremes' scatter on this mesh, under 2 %");
    recordMeasure("sloshing 80 x 60: |log decrement per period|", std::abs(decrement), "<", 0.02,
                  "2 % of the amplitude a period; the viscous estimate is " +
                      std::to_string(viscousDecayRate(nuWater) * exactPeriod));
    recordCurve("sloshingElevation", "80 x 60, (h_left - h_right) / 2", history.t, history.eta);
    testing::Test::RecordProperty("period", std::to_string(fit.period));
    testing::Test::RecordProperty("decayRate", std::to_string(fit.decayRate));
    EXPECT_LT(std::abs(periodError), 0.01);
    EXPECT_LT(std::abs(decrement), 0.02);
    EXPECT_LT(worstPeak, 0.03);
}

}  // namespace
}  // namespace numels::verification
