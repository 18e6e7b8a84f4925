// Zones on a unit square with gravity along -y and still water at y = 0.45:
// the extent and its blending, relaxation towards still water (alpha to the
// cells' exact fraction below the level, the velocity to rest) and the
// vertical damping; and the inputs a zone refuses.
#include "FieldTestSupport.hpp"
#include "InputError.hpp"
#include "fields/BoundaryBuilder.hpp"
#include "fields/FieldStore.hpp"
#include "mesh/PolyMesh.hpp"
#include "waves/Wave.hpp"
#include "waves/ZoneExtent.hpp"
#include "waves/Zones.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace numels::waves {
namespace {

using ::testing::HasSubstr;

struct ZoneFixture : ::testing::Test {
    std::unique_ptr<mesh::PolyMesh> mesh = test::unitSquare(10);
    fields::FieldStore store;
    fields::CellField<double> alpha{"alpha", *mesh, 0.0};
    ZoneFixture() {
        fields::Gravity gravity;
        gravity.g = Vec3(0, -9.81, 0);
        gravity.referenceLevel = 0.45;
        store.setGravity(gravity);
        fields::buildBoundary(alpha, Dict::parse(R"({"left": {"alpha": "zeroGradient"}, "right": {"alpha": "zeroGradient"},
                                                     "walls": {"alpha": "zeroGradient"}, "frontAndBack": {"alpha": "empty"}})",
                                                 "case.json"),
                              store);
    }
    Zones zones(const std::string& json) { return Zones(Dict::parse(json, "case.json"), *mesh, store); }
    std::string zoneError(const std::string& json) {
        try {
            zones(json);
        } catch (const InputError& e) {
            return e.what();
        }
        return "(no error)";
    }
};

TEST_F(ZoneFixture, ExtentHoldsTheCellsPastItsStartWithTheNamedBlending) {
    const Dict d = Dict::parse(R"({"from": [0.6, 0, 0], "to": [1.0, 0, 0]})", "case.json");
    ParamSpec spec;
    ZoneExtent::declare(spec, "exponential", 3.5);
    const ZoneExtent extent(*mesh, d.validated(spec, "zone"), "outlet");
    EXPECT_EQ(extent.cells().size(), 40u);  // the last four columns of 10
    for (std::size_t i = 0; i < extent.cells().size(); ++i) {
        const double x = mesh->geometry().C[extent.cells()[i]].x();
        const double xi = (x - 0.6) / 0.4;
        EXPECT_NEAR(extent.weights()[i], (std::exp(std::pow(xi, 3.5)) - 1) / (std::numbers::e - 1), 1e-14);
    }
    const Dict sine = Dict::parse(R"({"from": [0.6, 0, 0], "to": [1.0, 0, 0], "blending": "sine"})", "case.json");
    EXPECT_NEAR(ZoneExtent(*mesh, sine.validated(spec, "zone"), "outlet").weight(0.5), 0.5, 1e-15);
}

TEST_F(ZoneFixture, RelaxationTakesAlphaToTheStillWaterAndTheVelocityToRest) {
    Zones z = zones(R"({"outlet": {"type": "relaxation", "from": [0.6, 0, 0], "to": [0.8, 0, 0], "rate": 5}})");
    std::vector<Vec3> U(static_cast<std::size_t>(mesh->nCells()), Vec3(0.3, 0.1, 0));
    z.update(1.0, U);
    const auto& C = mesh->geometry().C;
    for (Index c = 0; c < mesh->nCells(); ++c) {
        const double xi = std::min((C[c].x() - 0.6) / 0.2, 1.0);
        const double expected = xi > 0 ? 5 * (std::exp(std::pow(xi, 3.5)) - 1) / (std::numbers::e - 1) : 0.0;
        EXPECT_NEAR(z.rate()[c], expected, 1e-12);
        EXPECT_EQ(z.target()[c], Vec3::Zero());
    }
    // Over a long step alpha reaches the still water: the cells of the row
    // 0.4 < y < 0.5 hold half their volume below 0.45; over dt its
    // difference decays by e^{-r dt}.
    std::fill(alpha.values().begin(), alpha.values().end(), 0.2);
    z.relaxAlpha(alpha, 1.0, 1e5);
    for (Index c = 0; c < mesh->nCells(); ++c) {
        const double still = C[c].y() < 0.4 ? 1.0 : (C[c].y() > 0.5 ? 0.0 : 0.5);
        EXPECT_NEAR(alpha[c], C[c].x() > 0.6 ? still : 0.2, 1e-12) << "cell " << c;
    }
    std::fill(alpha.values().begin(), alpha.values().end(), 0.2);
    z.relaxAlpha(alpha, 1.0, 0.1);
    const Index last = mesh->nCells() - 1;  // top right: dry still water, weight 1
    EXPECT_NEAR(alpha[last], 0.2 * std::exp(-0.5), 1e-12);
}

TEST_F(ZoneFixture, RelaxationTowardsTheWaveTakesItsVelocityAndItsSurface) {
    // A long, low wave on the 0.45 m of water: the tangent plane through each
    // cell is the surface to second order in the slope.
    const auto wave = registry::Registry<Wave>::instance().create(
        {Vec3(0, -9.81, 0), 0.45},
        Dict::parse(R"({"type": "airy", "height": 0.06, "wavelength": 20, "depth": 0.45, "ramp": 0})", "case.json"));
    store.setWave(wave.get());
    Zones z = zones(R"({"inlet": {"type": "relaxation", "from": [0.2, 0, 0], "to": [0, 0, 0], "rate": 5,
                                  "target": "wave", "blending": "linear"}})");
    std::vector<Vec3> U(static_cast<std::size_t>(mesh->nCells()), Vec3::Zero());
    const double t = 1.3;
    z.update(t, U);
    std::fill(alpha.values().begin(), alpha.values().end(), 0.0);
    z.relaxAlpha(alpha, t, 1e5);
    const auto& C = mesh->geometry().C;
    for (Index c = 0; c < mesh->nCells(); ++c) {
        if (C[c].x() > 0.2) {
            EXPECT_EQ(z.rate()[c], 0.0);
            continue;
        }
        const double level = 0.45 + wave->elevation(C[c], t);
        const double below = std::clamp((level - (C[c].y() - 0.05)) / 0.1, 0.0, 1.0);
        EXPECT_NEAR(alpha[c], below, 1e-4) << "cell " << c;
        EXPECT_NEAR((z.target()[c] - below * wave->velocity(C[c], t)).norm(), 0.0, 1e-12) << "cell " << c;
    }
}

TEST_F(ZoneFixture, VerticalDampingRelaxesOnlyTheVerticalVelocity) {
    Zones z = zones(R"({"beach": {"type": "verticalDamping", "from": [0.5, 0, 0], "to": [1.0, 0, 0], "f1": 4, "f2": 2}})");
    std::vector<Vec3> U(static_cast<std::size_t>(mesh->nCells()), Vec3(0.3, -0.5, 0));
    z.update(0.0, U);
    const Index last = mesh->nCells() - 1;  // xi = 0.9 there
    const double w = (std::exp(0.81) - 1) / (std::numbers::e - 1);
    EXPECT_NEAR(z.rate()[last], (4 + 2 * 0.5) * w, 1e-12);
    EXPECT_NEAR((z.target()[last] - Vec3(0.3, 0, 0)).norm(), 0.0, 1e-15);
    // alpha is left alone.
    std::fill(alpha.values().begin(), alpha.values().end(), 0.2);
    z.relaxAlpha(alpha, 0.0, 1.0);
    EXPECT_EQ(alpha[last], 0.2);
}

TEST_F(ZoneFixture, BadZonesAreInputErrorsAtTheirKeys) {
    EXPECT_THAT(zoneError(R"({"outlet": {"type": "relaxation", "from": [2, 0, 0], "to": [3, 0, 0], "rate": 5}})"),
                HasSubstr("holds no cell of the mesh"));
    EXPECT_THAT(zoneError(R"({"outlet": {"type": "relaxation", "from": [0.5, 0, 0], "to": [0.5, 0, 0], "rate": 5}})"),
                HasSubstr("must differ"));
    EXPECT_THAT(zoneError(R"({"outlet": {"type": "relaxation", "from": [0.5, 0, 0], "to": [1, 0, 0], "rate": 5,
                             "target": "wave"}})"),
                HasSubstr("needs a wave"));
    EXPECT_THAT(zoneError(R"({"outlet": {"type": "relaxation", "from": [0.5, 0, 0], "to": [1, 0, 0]}})"),
                HasSubstr("rate"));
    EXPECT_THAT(zoneError(R"({"outlet": {"type": "relaxation", "from": [0.5, 0, 0], "to": [1, 0, 0], "rate": 1,
                             "blending": "cubic"}})"),
                HasSubstr("exponential"));
    EXPECT_THAT(zoneError(R"({"outlet": {"type": "sponge"}})"), HasSubstr("relaxation"));
}

}  // namespace
}  // namespace numels::waves
