// The Martin & Moyce (1952) dam break, n^2 = 2 (cases/damBreak, closed tank,
// 112 x 42 cells, a/16): the surge front Z = z/a against their Table 2 at
// T = t sqrt(2 g / a), the residual height H = eta/(2a) at the back wall
// against their Table 6 at tau = t sqrt(g/a) (max |H - H_exp| for tau <= 2.5,
// the reference README's measure), the water volume conserved in the closed
// tank, and alpha bounded at every step.
//
// The front is the largest x of a floor cell with alpha >= 0.5, linearly
// interpolated between that cell and the next one along the floor (the
// reference data's README: "the largest x on the floor where alpha >= 0.5").
// Measures: the RMS of (Z_sim - Z_exp) / Z_exp over the table points with
// 0.84 <= T <= 3.3, without a time shift and with the best constant shift in
// T (simulations run ahead of the experiment, whose gate took time to open).
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

// A namespace of its own: test files compile in batches (tests/CMakeLists.txt).
namespace numels::verification::damBreak {
namespace {

constexpr double a = 0.05715, g = 9.81;

// How far alpha >= 0.5 reaches along `along` in the row of cells next to the
// wall normal to `across` (the floor: along x, across y; the back wall: along
// y, across x), alpha interpolated linearly to 0.5 between the last cell at
// or above it and the next.
double reachAlongWall(const algorithm::TwoPhaseFlow& s, const mesh::PolyMesh& mesh, int along, int across) {
    const auto& C = mesh.geometry().C;
    double wall = 1e300;
    for (Index c = 0; c < mesh.nCells(); ++c) wall = std::min(wall, C[c][across]);
    std::map<double, double> row;  // position along the wall -> alpha
    for (Index c = 0; c < mesh.nCells(); ++c)
        if (C[c][across] < wall + 1e-9) row[C[c][along]] = s.alpha()[c];
    double reach = 0, previousX = 0, previousAlpha = 1;
    for (const auto& [x, alpha] : row) {
        if (alpha >= 0.5) reach = x;
        else if (previousAlpha >= 0.5) reach = previousX + (previousAlpha - 0.5) / (previousAlpha - alpha) * (x - previousX);
        else break;
        previousX = x;
        previousAlpha = alpha;
    }
    return reach;
}

struct DamBreakResult {
    std::vector<double> T, Z;    ///< the front history
    std::vector<double> tau, H;  ///< the residual height at the back wall
    double volumeChange = 0, minAlpha = 1, maxAlpha = 0;
};

DamBreakResult runDamBreak() {
    TwoPhaseRun r("damBreak", {"output.fields=[]"});
    DamBreakResult out;
    const double scale = std::sqrt(2.0 * g / a);
    while (r.loop->step()) {
        out.T.push_back(r.loop->time().time() * scale);
        out.Z.push_back(reachAlongWall(*r.solver, *r.mesh, 0, 1) / a);
        out.tau.push_back(r.loop->time().time() * std::sqrt(g / a));
        out.H.push_back(reachAlongWall(*r.solver, *r.mesh, 1, 0) / (2 * a));
        out.volumeChange = std::max(out.volumeChange, std::abs(r.solver->waterVolume() / r.solver->initialWaterVolume() - 1));
        out.minAlpha = std::min(out.minAlpha, r.solver->minAlpha());
        out.maxAlpha = std::max(out.maxAlpha, r.solver->maxAlpha());
    }
    return out;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
    for (std::size_t i = 1; i < x.size(); ++i)
        if (x[i] >= at) return y[i - 1] + (y[i] - y[i - 1]) * (at - x[i - 1]) / (x[i] - x[i - 1]);
    return y.back();
}

// RMS of the relative front error over 0.84 <= T <= 3.3, the simulation shifted by `shift` in T.
double frontRms(const DamBreakResult& r, const ReferenceTable& ref, double shift) {
    const auto T = ref.column("T"), Z = ref.column("Z");
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < T.size(); ++i)
        if (T[i] >= 0.84 && T[i] <= 3.3) {
            const double z = interpolate(r.T, r.Z, T[i] - shift);
            sum += std::pow((z - Z[i]) / Z[i], 2);
            ++n;
        }
    return std::sqrt(sum / n);
}

// max |H - H_exp| over Table 6's points with tau <= 2.5.
double residualHeightError(const DamBreakResult& r, const ReferenceTable& ref) {
    const auto tau = ref.column("tau"), H = ref.column("H");
    double worst = 0;
    for (std::size_t i = 0; i < tau.size(); ++i)
        if (tau[i] > 0 && tau[i] <= 2.5) worst = std::max(worst, std::abs(interpolate(r.tau, r.H, tau[i]) - H[i]));
    return worst;
}

TEST(DamBreak, MartinMoyceFrontVolumeAndBounds) {
    const auto r = runDamBreak();
    const auto ref = ReferenceTable::read(referenceDataDir() / "martin_moyce1952_n2_2_surge_front.csv");
    const double unshifted = frontRms(r, ref, 0.0);
    double best = 1e300, bestShift = 0;
    for (double shift = 0; shift <= 0.6 + 1e-12; shift += 0.01) {
        const double e = frontRms(r, ref, shift);
        if (e < best) best = e, bestShift = shift;
    }
    RecordProperty("frontRmsUnshifted", std::to_string(unshifted));
    RecordProperty("frontRmsShifted", std::to_string(best));
    RecordProperty("bestShiftT", std::to_string(bestShift));
    const double heightError =
        residualHeightError(r, ReferenceTable::read(referenceDataDir() / "martin_moyce1952_n2_2_residual_height.csv"));
    RecordProperty("residualHeightMaxError", std::to_string(heightError));
    std::printf("front RMS %.4f unshifted, %.4f with a shift of %.2f in T; residual height max error %.4f; volume "
                "%.2e; alpha [%.2e, 1%+.2e]\n",
                unshifted, best, bestShift, heightError, r.volumeChange, r.minAlpha, r.maxAlpha - 1);
    EXPECT_LT(r.volumeChange, 1e-10);
    EXPECT_GE(r.minAlpha, -1e-6);
    EXPECT_LE(r.maxAlpha, 1.0 + 1e-6);
    EXPECT_LT(best, 0.03);
    EXPECT_LT(unshifted, 0.15);
    EXPECT_LT(heightError, 0.05);
}

}  // namespace
}  // namespace numels::verification::damBreak
