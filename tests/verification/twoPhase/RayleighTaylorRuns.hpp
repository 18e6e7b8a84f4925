// cases/rayleighTaylor: He, Chen & Zhang (1999), the single-mode
// Rayleigh-Taylor instability at At = 0.5, Re = 256 in a box W x 4W
// (W = 0.25 m, periodic in x), against their bubble and spike tip heights
// (tests/verification/data/he1999_rayleigh_taylor_tip_positions.csv; y in
// units of 4W = 1 m, so the numbers are metres, against t* = t sqrt(g/W)).
//  * Tips: the case's interfaceFront objects along -y. "spike" searches every
//    cell: the lowest reach of the heavy fluid (alpha >= 0.5) is the spike
//    tip at x = W/2. "bubble" searches the cells within bandHalfWidth of the
//    plane x = 0 (set to one cell width, so only the column next to it): the
//    lowest heavy fluid there is the top of the light bubble. Both are
//    interpolated to alpha = 0.5 between cell centres; y = -front.
//  * Measure: at each reference time, the simulated tip (linear in t
//    between steps) minus the reference, in units of W; the RMS over the
//    reference points with t* <= the run's end, per tip.
#pragma once
#include "CaseRunner.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace numels::verification::rayleighTaylor {

constexpr double g = 9.81, W = 0.25;

struct TipErrors {
    double bubbleRms = 0, spikeRms = 0;      ///< RMS of (y_sim - y_ref) / W
    double bubbleWorst = 0, spikeWorst = 0;  ///< the largest |y_sim - y_ref| / W
    std::size_t points = 0;                  ///< reference points compared
    std::vector<double> tStar, bubble, spike;  ///< the simulated tips [m] against t*
    double seconds = 0;                      ///< the run's wall time
    double heavyVolumeChange = 0;            ///< the largest |V(t) / V(0) - 1| of phase 1
    double minAlpha = 0, maxAlpha = 1;
};

/// The overrides that run the case on W/dx = n (n x 4n cells, bandHalfWidth one cell).
inline std::vector<std::string> gridOverrides(int n) {
    return {"mesh.blocks.0.cells=[" + std::to_string(n) + "," + std::to_string(4 * n) + ",1]",
            "output.functions.1.bandHalfWidth=" + exactNumber(W / n)};
}

inline double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
    for (std::size_t i = 1; i < x.size(); ++i)
        if (x[i] >= at) return y[i - 1] + (y[i] - y[i - 1]) * (at - x[i - 1]) / (x[i] - x[i - 1]);
    return y.back();
}

/// Runs the case on W/dx = n to t* = tStarEnd (with `more` overrides) and compares its tips with He et al.
inline TipErrors runAndCompare(int n, double tStarEnd, const std::vector<std::string>& more = {}) {
    auto overrides = gridOverrides(n);
    overrides.insert(overrides.end(), more.begin(), more.end());
    overrides.push_back("time.endTime=" + exactNumber(tStarEnd / std::sqrt(g / W)));
    overrides.push_back("output.fields=[]");
    TwoPhaseRun r("rayleighTaylor", overrides);
    TipErrors e;
    r.loop->run();  // with the function objects
    const TwoPhaseBounds bounds = twoPhaseBounds(r.outputDir);
    e.heavyVolumeChange = bounds.volumeChange;
    e.minAlpha = bounds.minAlpha;
    e.maxAlpha = bounds.maxAlpha;
    e.seconds = stageSeconds(*r.loop, "total");
    const auto spike = ReferenceTable::read(r.outputDir / "history" / "spike.csv");
    const auto bubble = ReferenceTable::read(r.outputDir / "history" / "bubble.csv");
    for (double t : spike.column("t [s]")) e.tStar.push_back(t * std::sqrt(g / W));
    for (double s : spike.column("front [m]")) e.spike.push_back(-s);
    for (double s : bubble.column("front [m]")) e.bubble.push_back(-s);

    const auto ref = ReferenceTable::read(referenceDataDir() / "he1999_rayleigh_taylor_tip_positions.csv");
    const auto tRef = ref.column("t_star"), bRef = ref.column("y_bubble"), sRef = ref.column("y_spike");
    double b2 = 0, s2 = 0;
    for (std::size_t i = 0; i < tRef.size(); ++i) {
        if (tRef[i] > e.tStar.back() + 1e-9) continue;
        const double db = (interpolate(e.tStar, e.bubble, tRef[i]) - bRef[i]) / W;
        const double ds = (interpolate(e.tStar, e.spike, tRef[i]) - sRef[i]) / W;
        b2 += db * db, s2 += ds * ds;
        e.bubbleWorst = std::max(e.bubbleWorst, std::abs(db));
        e.spikeWorst = std::max(e.spikeWorst, std::abs(ds));
        ++e.points;
    }
    e.bubbleRms = std::sqrt(b2 / static_cast<double>(e.points));
    e.spikeRms = std::sqrt(s2 / static_cast<double>(e.points));
    return e;
}

}  // namespace numels::verification::rayleighTaylor
