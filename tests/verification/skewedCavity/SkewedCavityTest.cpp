// cases/skewedCavity (45 degrees, Re = 100): the primary vortex strength
// psi_min on 16^2, 32^2, 64^2. With the over-relaxed correction it converges
// (successive differences fall); without correction ("none") it settles on a
// visibly different value. And u along the line A-B (bottom midpoint to lid
// midpoint, parallel to the side walls) against Erturk & Dursun (2007) at
// their 17 points: RMS difference in lid-speed units, tolerance 0.01 as for
// Ghia (tests/verification/data/, whose header says how sure the source is).
#include "CaseRunner.hpp"
#include "Record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace numels::verification {
namespace {

struct Profile {
    std::vector<Vec3> points;
    std::vector<double> u;
};

Profile erturkLineAB() {
    const auto table = ReferenceTable::read(referenceDataDir() / "erturk2007_skewed_cavity_beta45_re100_u_lineAB.csv");
    Profile p;
    const auto x = table.column("x"), y = table.column("y");
    p.u = table.column("u");
    for (std::size_t i = 0; i < x.size(); ++i) p.points.emplace_back(x[i], y[i], 0.05);
    return p;
}

// Distance from A = (0.5, 0) along A-B.
double alongAB(const Vec3& x) { return std::hypot(x.x() - 0.5, x.y()); }

// label names the run on the report's profile figure.
double rmsAgainstErturk(const fields::CellField<Vec3>& U, const std::string& label) {
    const Profile reference = erturkLineAB();
    // The ends lie on the walls, where the cell sample is not the wall value: compare inside.
    const std::vector<Vec3> inner(reference.points.begin() + 1, reference.points.end() - 1);
    const auto u = sampleComponent(U, 0, inner);
    double sum = 0;
    for (std::size_t i = 0; i < inner.size(); ++i) sum += std::pow(u[i] - reference.u[i + 1], 2);
    std::vector<double> s;
    for (const Vec3& x : inner) s.push_back(alongAB(x));
    recordCurve("skewedCavityLineAB", label, s, u);
    return std::sqrt(sum / static_cast<double>(inner.size()));
}

double psiMin(int n, const std::string& correction, double* erturkRms = nullptr) {
    FlowRun r("skewedCavity", {"mesh.blocks.0.cells=[" + std::to_string(n) + "," + std::to_string(n) + ",1]",
                               "schemes.nonOrthogonalCorrection=" + correction, "output.functions=[]"});
    r.run();
    EXPECT_TRUE(r.solver->steady());
    const double psi = primaryVortex(r.solver->U()).psi;
    testing::Test::RecordProperty(correction + std::to_string(n), std::to_string(psi));
    const double rms = rmsAgainstErturk(r.solver->U(), correction + ", " + std::to_string(n) + "^2");
    testing::Test::RecordProperty("erturkRms_" + correction + std::to_string(n), std::to_string(rms));
    if (erturkRms) *erturkRms = rms;
    return psi;
}

TEST(SkewedCavity, OverRelaxedConvergesWhereNoCorrectionIsOff) {
    double rms16 = 0, rms32 = 0, rms64 = 0;
    const double p16 = psiMin(16, "overRelaxed", &rms16), p32 = psiMin(32, "overRelaxed", &rms32),
                 p64 = psiMin(64, "overRelaxed", &rms64);
    recordMeasure("u RMS against Erturk & Dursun on A-B, overRelaxed 64^2", rms64, "<", 0.01,
                  "Erturk & Dursun 2007, 15 inner points; 1% of the lid speed");
    EXPECT_LT(rms64, 0.01);  // Erturk & Dursun's u on the line A-B
    recordMeasure("|psi_min(64^2) - psi_min(32^2)|, overRelaxed", std::abs(p64 - p32), "<", std::abs(p32 - p16),
                  "|psi_min(32^2) - psi_min(16^2)|");
    EXPECT_LT(std::abs(p64 - p32), std::abs(p32 - p16));  // the grid sequence converges
    double rmsNone = 0;
    const double none64 = psiMin(64, "none", &rmsNone);
    recordMeasure("u RMS against Erturk & Dursun on A-B, none 64^2", rmsNone, ">", 5 * rms64,
                  "5 x the overRelaxed 64^2 RMS");
    EXPECT_GT(rmsNone, 5 * rms64);  // and uncorrected it is visibly off the published profile
    // Uncorrected, the fine-grid answer is further from the corrected one than
    // the corrected grids are from each other.
    recordMeasure("|psi_min(none) - psi_min(overRelaxed)|, 64^2", std::abs(none64 - p64), ">",
                  2.0 * std::abs(p64 - p32), "2 x |psi_min(64^2) - psi_min(32^2)|, overRelaxed");
    EXPECT_GT(std::abs(none64 - p64), 2.0 * std::abs(p64 - p32));
    recordCurve("skewedCavityRms", "overRelaxed", {1.0 / 16, 1.0 / 32, 1.0 / 64}, {rms16, rms32, rms64});
    recordCurve("skewedCavityRms", "none", {1.0 / 64}, {rmsNone});
    recordCurve("skewedCavityPsiMin", "overRelaxed", {1.0 / 16, 1.0 / 32, 1.0 / 64}, {p16, p32, p64});
    recordCurve("skewedCavityPsiMin", "none", {1.0 / 64}, {none64});
    const Profile reference = erturkLineAB();
    std::vector<double> s;
    for (const Vec3& x : reference.points) s.push_back(alongAB(x));
    recordCurve("skewedCavityLineAB", "Erturk & Dursun 2007", s, reference.u, CurveKind::reference);
}

}  // namespace
}  // namespace numels::verification
