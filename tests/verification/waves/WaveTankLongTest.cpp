// cases/waveTank as the issue sets it (label long): kh = 1, H/lambda = 0.01,
// 6 wavelengths of tank and a 2-wavelength relaxation zone: the wavelength,
// the loss along the gauges, the reflection with the zone and without it.
#include "WaveTankRuns.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace numels::verification::waveTankLong {
namespace {

using waveTank::Tank;
using waveTank::TankResult;

void print(const char* name, const Tank& t, const TankResult& r) {
    std::printf("%s: %g cells, %d steps; wavelength/theory %.4f, loss %.4f a wavelength, incident/a %.4f, K_R %.4f, "
                "volume %+.2e\n",
                name, r.cells, r.steps, r.wavelengthRatio, r.lossPerWavelength, r.incident / (0.5 * t.height),
                r.reflection, r.volumeChange);
    for (std::size_t j = 0; j < r.x.size(); ++j)
        std::printf("  x/lambda %.2f  A/a %.4f\n", r.x[j] / t.wavelength, r.amplitude[j] / (0.5 * t.height));
}

TEST(WaveTankLong, IntermediateDepthWaveKeepsItsWavelengthAndIsAbsorbedAtTheOutlet) {
    const Tank t;  // 30 cells a wavelength, 10 a wave height
    const TankResult r = waveTank::runTank(t);
    print("default", t, r);
    EXPECT_NEAR(r.wavelengthRatio, 1.0, 0.01);
    EXPECT_LT(std::abs(r.lossPerWavelength), 0.02);
    EXPECT_LT(r.reflection, 0.05);
    EXPECT_LT(std::abs(r.volumeChange), 1e-3);
}

TEST(WaveTankLong, WithoutTheZoneTheEndWallReflectsTheWave) {
    // The same tank ending in its wall at 6 wavelengths: the figure the zone is measured against.
    Tank t;
    t.zone = 0;
    const TankResult r = waveTank::runTank(t);
    print("no zone", t, r);
    EXPECT_GT(r.reflection, 0.5);
}

}  // namespace
}  // namespace numels::verification::waveTankLong
