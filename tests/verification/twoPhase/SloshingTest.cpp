// cases/sloshing on its own mesh (40 x 30 cells, 2.5 cm; HRIC for alpha): the
// first natural period within 2 % of linear theory (the bar); the
// amplitude neither damped nor grown by more than 2 % a period, and every
// extreme within 6 % of the initial amplitude (the extremes scatter by about
// 3 % on this mesh, more than the viscous decay of 0.2 % a period, so the
// sign of the decay is not asserted); the water volume conserved and alpha
// bounded. SloshingRuns.hpp says how each is measured.
#include "Record.hpp"
#include "SloshingRuns.hpp"

#include <gtest/gtest.h>

namespace numels::verification {
namespace {

using namespace sloshing;

TEST(Sloshing, FirstModePeriodAndDecayOnTheDefaultMesh) {
    TwoPhaseRun r("sloshing", {"output.fields=[]"});
    r.loop->run();  // with the function objects
    const auto [volumeChange, minAlpha, maxAlpha] = twoPhaseBounds(r.outputDir);
    const ModeHistory history = readGauges(r.outputDir);
    const ModeFit fit = fitMode(history);
    const double exactPeriod = 2 * std::numbers::pi / linearOmega();
    const double periodError = (fit.period - exactPeriod) / exactPeriod;
    const double decrement = fit.decayRate * fit.period;  // ln(a_n / a_{n+1}) per period
    const double viscousDecrement = viscousDecayRate(nuWater) * exactPeriod;

    // 3.6 s is 3.04 periods: crossings at (2j + 1) T / 4, six of them, and no spurious one.
    EXPECT_EQ(fit.crossings.size(), 6u);
    ASSERT_GE(fit.crossings.size(), 2u);
    // The initial surface: the column mean of a cos(k x) over the wall cells, from the exact cut fractions.
    const double dx = 0.025;
    EXPECT_NEAR(history.eta.front(), amplitude * std::sin(k * dx) / (k * dx), 1e-9);

    recordMeasure("sloshing 40 x 30: |period error| against omega^2 = g k tanh kh", std::abs(periodError), "<", 0.02,
                  "the issue's bar, 2 %");
    double worstPeak = 0;
    for (double peak : fit.peakHeights) worstPeak = std::max(worstPeak, std::abs(peak / fit.peakHeights.front() - 1));
    recordMeasure("sloshing 40 x 30: |log decrement per period|", std::abs(decrement), "<", 0.02,
                  "2 % of the amplitude a period; the viscous estimate is " + std::to_string(viscousDecrement));
    recordMeasure("sloshing 40 x 30: largest |extreme / initial amplitude - 1|", worstPeak, "<", 0.06,
                  "the extremes' scatter on this mesh, about 3 %");
    recordMeasure("sloshing 40 x 30: largest water volume change", volumeChange, "<", 1e-10, "the closed tank");
    recordCurve("sloshingElevation", "40 x 30, (h_left - h_right) / 2", history.t, history.eta);
    RecordProperty("period", std::to_string(fit.period));
    RecordProperty("decayRate", std::to_string(fit.decayRate));
    EXPECT_LT(std::abs(periodError), 0.02);
    EXPECT_LT(std::abs(decrement), 0.02);
    EXPECT_LT(worstPeak, 0.06);
    EXPECT_EQ(fit.peakHeights.size(), 6u);  // t = 0 and the five extremes between crossings
    EXPECT_LT(volumeChange, 1e-10);
    EXPECT_GE(minAlpha, -1e-6);
    EXPECT_LE(maxAlpha, 1 + 1e-6);
}

}  // namespace
}  // namespace numels::verification
