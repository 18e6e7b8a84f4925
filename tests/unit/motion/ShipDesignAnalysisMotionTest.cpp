// motion SDA (OpenFOAM's ship-design-analysis tank motion) with the
// sloshingTank2D tutorial's values at scale 1:50: it starts where the mesh
// was built; its velocities are the time derivatives of its pose; the roll
// stays within rollAmax and the sway and heave within twice their scaled
// amplitudes.
#include "dictionary/Dict.hpp"
#include "motion/MeshMotion.hpp"
#include "registry/Registry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace numels::motion {
namespace {

std::unique_ptr<MeshMotion> tutorialMotion() {
    const Dict d = Dict::parse(R"({"type": "SDA", "CofG": [0, 0, 0], "lambda": 50, "rollAmax": 0.22654,
                                   "rollAmin": 0.10472, "heaveA": 3.79, "swayA": 2.34, "Q": 2, "Tp": 13.93,
                                   "Tpn": 11.93, "dTi": 0.059, "dTp": -0.001})",
                               "case.json");
    return registry::Registry<MeshMotion>::instance().create({}, d);
}

TEST(ShipDesignAnalysisMotion, StartsWhereTheMeshWasBuilt) {
    const auto p = tutorialMotion()->at(0.0);
    EXPECT_LT(p.state.position.norm(), 1e-15);
    EXPECT_LT(p.state.orientation.vec().norm(), 1e-15);
}

TEST(ShipDesignAnalysisMotion, VelocitiesAreTheDerivativesOfThePose) {
    const auto m = tutorialMotion();
    const double h = 1e-5;
    for (double t : {0.3, 5.0, 17.2, 33.9}) {
        const auto a = m->at(t - h), b = m->at(t + h), now = m->at(t);
        const Vec3 v = (b.state.position - a.state.position) / (2 * h);
        EXPECT_LT((v - now.state.velocity).norm(), 1e-6 * (1 + v.norm())) << t;
        const double roll = (b.state.rollPitchYaw().x() - a.state.rollPitchYaw().x()) / (2 * h);
        EXPECT_NEAR(now.state.angularVelocity.x(), roll, 1e-6 * (1 + std::abs(roll))) << t;
        EXPECT_EQ(now.state.angularVelocity.y(), 0.0);
        EXPECT_EQ(now.state.position.x(), 0.0);
    }
}

TEST(ShipDesignAnalysisMotion, AmplitudesAreTheScaledOnes) {
    const auto m = tutorialMotion();
    double roll = 0, sway = 0, heave = 0;
    for (double t = 0; t < 40; t += 0.01) {
        const auto s = m->at(t).state;
        roll = std::max(roll, std::abs(s.rollPitchYaw().x()));
        sway = std::max(sway, std::abs(s.position.y()));
        heave = std::max(heave, std::abs(s.position.z()));
    }
    EXPECT_LE(roll, 0.22654 + 1e-12);
    EXPECT_GT(roll, 0.10472);
    EXPECT_LE(sway, 2 * 2.34 / 50 + 1e-12);
    EXPECT_GT(sway, 2.34 / 50);
    EXPECT_LE(heave, 2 * 3.79 / 50 + 1e-12);
    EXPECT_GT(heave, 3.79 / 50);
}

}  // namespace
}  // namespace numels::motion
