// cases/waveTank, coarse (the default suite): three wavelengths of tank and
// a zone of 1.5, 20 cells a wavelength and 8 a wave height, ten periods:
// the generated wave's wavelength and amplitude along the gauges, and the
// water volume. The real comparison (6 wavelengths, finer meshes, the
// reflection with and without the zone, deep water) is WaveTankLongTest.cpp.
#include "WaveTankRuns.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace numels::verification::waveTank {
namespace {

void print(const char* name, const Tank& t, const TankResult& r) {
    std::printf("%s: %g cells, %d steps; wavelength/theory %.4f, loss %.4f a wavelength, K_R %.4f, volume %+.2e\n",
                name, r.cells, r.steps, r.wavelengthRatio, r.lossPerWavelength, r.reflection, r.volumeChange);
    for (std::size_t j = 0; j < r.x.size(); ++j)
        std::printf("  x/lambda %.2f  A/a %.4f\n", r.x[j] / t.wavelength, r.amplitude[j] / (0.5 * t.height));
}

TEST(WaveTank, CoarseTankCarriesTheWaveAtItsWavelengthAndAmplitude) {
    Tank t;
    t.height = 0.05;  // H/lambda = 0.02
    t.cellsPerWavelength = 20;
    t.cellsPerHeight = 8;
    t.tank = 3;
    t.zone = 1.5;
    t.maxGravityNumber = 4;
    t.periods = 10;
    const TankResult r = runTank(t);
    print("coarse", t, r);
    ASSERT_GE(r.x.size(), 6u);  // gauges the wave passed two periods before the end
    EXPECT_NEAR(r.wavelengthRatio, 1.0, 0.02);  // measured 0.989 on this mesh
    for (double A : r.amplitude) EXPECT_NEAR(A / (0.5 * t.height), 1.0, 0.08);  // 1.04 to 1.07
    EXPECT_LT(std::abs(r.lossPerWavelength), 0.02);  // a gain of 0.8 %
    EXPECT_LT(std::abs(r.volumeChange), 3e-3);       // 1.3e-3: the waves' mass transport before the zone holds it
}

TEST(WaveTank, SteepStokesWaveRunsIntoAVerticalDampingZone) {
    // H/lambda = 0.04, second order; the passive damping zone instead of the relaxation.
    Tank t;
    t.theory = "stokes2";
    t.height = 0.1;
    t.cellsPerWavelength = 20;
    t.cellsPerHeight = 8;
    t.tank = 3;
    t.zone = 1.5;
    t.zoneType = "verticalDamping";
    t.maxGravityNumber = 4;
    t.periods = 10;
    const TankResult r = runTank(t);
    print("stokes2", t, r);
    ASSERT_GE(r.x.size(), 6u);
    EXPECT_NEAR(r.wavelengthRatio, 1.0, 0.02);
    // Before the zone (at its start the partial reflection stands: 1.12).
    for (std::size_t j = 0; j < r.x.size(); ++j)
        if (r.x[j] < t.zoneStart() - 0.1 * t.wavelength) {
            EXPECT_NEAR(r.amplitude[j] / (0.5 * t.height), 1.0, 0.08);
        }
    // Damping w alone takes no water out: the waves' mass transport through
    // the inlet fills the closed tank (+2.1 % in ten periods), as it would a
    // flume without a return flow.
    EXPECT_GT(r.volumeChange, 0.0);
    EXPECT_LT(r.volumeChange, 0.04);
}

}  // namespace
}  // namespace numels::verification::waveTank
