// The MARIN 3-D dam break with a box on the default grid (cases/damBreak3D,
// h = 0.04 m, 50 465 cells) over 0-6 s against the measurements
// (data/kleefsman2005_spheric_test2_dambreak_box.csv), as Kleefsman et al.
// compared: the water heights H2 and H4 and the pressures P1, P3, P5, P7.
// Measures, over the simulation's own history times:
//   heights    RMS of H_sim - H_exp over 0-6 s, relative to the column height 0.55 m;
//   pressures  the time P1 first passes 1 kPa; the mean of each sensor over
//              0.5-6 s against the measured mean (the impact peak is a
//              millisecond wide and not resolved by this grid), relative to
//              rho g 0.55 = 5.4 kPa.
// Label "long": about 30 minutes on one core (ctest -L long).
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace numels::verification {
namespace {

double at(const std::vector<double>& t, const std::vector<double>& v, double time) {
    for (std::size_t i = 1; i < t.size(); ++i)
        if (t[i] >= time) return v[i - 1] + (v[i] - v[i - 1]) * (time - t[i - 1]) / (t[i] - t[i - 1]);
    return v.back();
}

double firstTimeAbove(const std::vector<double>& t, const std::vector<double>& v, double level) {
    for (std::size_t i = 1; i < t.size(); ++i)
        if (v[i] > level) return t[i - 1] + (t[i] - t[i - 1]) * (level - v[i - 1]) / (v[i] - v[i - 1]);
    return NAN;
}

struct Series {
    std::vector<double> t, v;
};

double rmsAgainst(const Series& sim, const Series& exp, double from, double to) {
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < sim.t.size(); ++i)
        if (sim.t[i] >= from && sim.t[i] <= to) {
            sum += std::pow(sim.v[i] - at(exp.t, exp.v, sim.t[i]), 2);
            ++n;
        }
    return std::sqrt(sum / n);
}

double meanOver(const Series& s, double from, double to) {
    double sum = 0, span = 0;
    for (std::size_t i = 1; i < s.t.size(); ++i)
        if (s.t[i - 1] >= from && s.t[i] <= to) {
            sum += 0.5 * (s.v[i] + s.v[i - 1]) * (s.t[i] - s.t[i - 1]);
            span += s.t[i] - s.t[i - 1];
        }
    return sum / span;
}

TEST(DamBreak3DLong, HeightsAndPressuresOverSixSeconds) {
    TwoPhaseRun r("damBreak3D", {"output.fields=[]"});
    r.loop->run();
    const auto measured = ReferenceTable::read(referenceDataDir() / "kleefsman2005_spheric_test2_dambreak_box.csv");
    const auto pressures = ReferenceTable::read(r.outputDir / "history" / "pressure.csv");
    const auto heights = ReferenceTable::read(r.outputDir / "history" / "heights.csv");
    const auto te = measured.column("t_s");
    auto exp = [&](const std::string& c) { return Series{te, measured.column(c)}; };
    const auto tp = pressures.column("t [s]");
    const auto th = heights.column("t [s]");
    const double column = 0.55, pressureScale = 1000 * 9.81 * column;

    const double h2 = rmsAgainst({th, heights.column("h@0 [m]")}, exp("H2_m"), 0, 6) / column;
    const double h4 = rmsAgainst({th, heights.column("h@1 [m]")}, exp("H4_m"), 0, 6) / column;
    const double arrival = firstTimeAbove(tp, pressures.column("p@0"), 1000);
    const double measuredArrival = firstTimeAbove(te, measured.column("P1_Pa"), 1000);
    const char* sensors[4] = {"P1_Pa", "P3_Pa", "P5_Pa", "P7_Pa"};
    double meanError[4];
    for (int i = 0; i < 4; ++i) {
        const Series sim{tp, pressures.column("p@" + std::to_string(i))};
        meanError[i] = std::abs(meanOver(sim, 0.5, 6) - meanOver(exp(sensors[i]), 0.5, 6)) / pressureScale;
    }
    std::printf("H2 RMS %.3f, H4 RMS %.3f of 0.55 m; P1 > 1 kPa at %.4f s (measured %.4f s); mean pressure error over "
                "0.5-6 s of 5.4 kPa: P1 %.3f P3 %.3f P5 %.3f P7 %.3f; water volume change %.2e\n",
                h2, h4, arrival, measuredArrival, meanError[0], meanError[1], meanError[2], meanError[3],
                r.solver->waterVolume() / r.solver->initialWaterVolume() - 1);
    EXPECT_LT(h2, 0.10);
    EXPECT_LT(h4, 0.10);
    EXPECT_NEAR(arrival, measuredArrival, 0.03);
    for (double e : meanError) EXPECT_LT(e, 0.10);
}

}  // namespace
}  // namespace numels::verification
