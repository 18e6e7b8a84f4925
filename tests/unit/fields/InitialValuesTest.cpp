#include "FieldTestSupport.hpp"

#include "InputError.hpp"
#include "fields/InitialValues.hpp"
#include "mesh/PolyMesh.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

namespace numels {
namespace {

TEST(InitialValues, SampledCircleGivesItsAreaToSamplingAccuracy) {
    const auto mesh = test::unitSquare(32);
    fields::CellField<double> alpha("alpha", *mesh, 0.0);
    fields::setInitialValues(alpha, Dict::parse(R"({"value": 0, "samples": 6, "regions": [
        {"type": "cylinder", "centre": [0.5, 0.75, 0], "radius": 0.15, "value": 1}]})", "case.json"));
    const double exact = std::numbers::pi * 0.15 * 0.15 * 0.1;
    EXPECT_NEAR(test::volumeIntegral(alpha), exact, 2e-3 * exact);  // measured 8e-4: the midpoint samples of the tetrahedra
    for (Index c = 0; c < alpha.size(); ++c) {
        EXPECT_GE(alpha[c], 0.0);
        EXPECT_LE(alpha[c], 1.0);
    }
}

TEST(InitialValues, HalfSpaceCutsCellsByItsPlaneNotByTheirCentres) {
    // y <= 0.53 on 8 x 8 cells: cell centres would give 0.5 or 0.625 of the square.
    const auto mesh = test::unitSquare(8);
    fields::CellField<double> alpha("alpha", *mesh, 0.0);
    fields::setInitialValues(alpha, Dict::parse(R"({"regions": [
        {"type": "halfSpace", "point": [0, 0.53, 0], "normal": [0, 1, 0], "value": 1}]})", "case.json"));
    EXPECT_NEAR(test::volumeIntegral(alpha), 0.053, 1e-14);  // of a 1 x 1 x 0.1 box
}

TEST(InitialValues, LaterRegionsOverrideEarlierOnes) {
    const auto mesh = test::unitSquare(20);
    fields::CellField<double> alpha("alpha", *mesh, 0.0);
    // A box of 1 with a box of 0 inside it: what remains is the difference.
    fields::setInitialValues(alpha, Dict::parse(R"({"value": 0, "regions": [
        {"type": "box", "min": [0.2, 0.2, -1], "max": [0.8, 0.8, 1], "value": 1},
        {"type": "box", "min": [0.4, 0.4, -1], "max": [0.6, 0.6, 1], "value": 0}]})", "case.json"));
    EXPECT_NEAR(test::volumeIntegral(alpha), (0.36 - 0.04) * 0.1, 1e-12);
}

TEST(InitialValues, VectorValuesAndErrors) {
    const auto mesh = test::unitSquare(4);
    fields::CellField<Vec3> U("U", *mesh, Vec3::Zero());
    fields::setInitialValues(U, Dict::parse(R"({"value": [1, 2, 0]})", "case.json"));
    EXPECT_TRUE(U[3].isApprox(Vec3(1, 2, 0)));
    auto errorOf = [&](const std::string& json) {
        try {
            fields::setInitialValues(U, Dict::parse(json, "case.json"));
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_THAT(errorOf(R"({"value": 1})"), testing::HasSubstr("expected 3-vector"));
    EXPECT_THAT(errorOf(R"({"regions": [{"type": "sphere", "centre": [0, 0, 0], "radius": 1}]})"),
                testing::HasSubstr("missing required key \"value\""));
    EXPECT_THAT(errorOf(R"({"regions": [{"type": "circle", "value": [0, 0, 0]}]})"),
                testing::HasSubstr("unknown region \"circle\""));
}

}  // namespace
}  // namespace numels
