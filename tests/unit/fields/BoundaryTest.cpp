#include "FieldTestSupport.hpp"

#include "InputError.hpp"
#include "fields/BoundaryBuilder.hpp"
#include "mesh/PolyMesh.hpp"

#include <algorithm>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace numels {
namespace {

using testing::HasSubstr;

struct BoundaryFixture : testing::Test {
    std::unique_ptr<mesh::PolyMesh> mesh = test::unitSquare(4);
    fields::FieldStore store;
    std::vector<double> phi = std::vector<double>(mesh->nFaces(), 0.0);
    void SetUp() override { store.addFaceScalar("phi", &phi); }
    std::string errorOf(const std::function<void()>& f) {
        try {
            f();
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    }
};

TEST_F(BoundaryFixture, EmptyPatchesGetEmptyWithoutBeingNamed) {
    fields::CellField<double> alpha("alpha", *mesh, 0.5);
    fields::buildBoundary(alpha, Dict::parse(R"({"left": {"alpha": {"type": "fixedValue", "value": 1}},
        "right": {"alpha": "zeroGradient"}, "walls": {"alpha": "zeroGradient"}})", "case.json"), store);
    alpha.correctBoundary();
    const Index left = mesh->findPatch("left");
    EXPECT_DOUBLE_EQ(alpha.boundary(left).values()[0], 1.0);
    EXPECT_DOUBLE_EQ(alpha.boundary(mesh->findPatch("right")).values()[0], 0.5);
    EXPECT_TRUE(alpha.boundary(left).fixesValue());
}

TEST_F(BoundaryFixture, InletOutletFollowsTheFluxSign) {
    fields::CellField<double> alpha("alpha", *mesh, 0.25);
    fields::buildBoundary(alpha, Dict::parse(R"({"left": {"alpha": {"type": "inletOutlet", "inletValue": 1}},
        "right": {"alpha": "zeroGradient"}, "walls": {"alpha": "zeroGradient"}})", "case.json"), store);
    const auto& p = mesh->patches()[mesh->findPatch("left")];
    phi[p.start] = -1.0;     // entering
    phi[p.start + 1] = 1.0;  // leaving
    alpha.correctBoundary();
    const auto v = alpha.boundary(mesh->findPatch("left")).values();
    EXPECT_DOUBLE_EQ(v[0], 1.0);
    EXPECT_DOUBLE_EQ(v[1], 0.25);
}

// stillWaterAlpha on the left side (x = 0, four faces 0.25 high) with the
// still-water level at y = 0.6: where flow enters, each face's wetted
// fraction (1, 1, 0.4, 0); where it leaves, the cell's value. The level
// follows the run's gravity, as it does when the mesh moves.
TEST_F(BoundaryFixture, StillWaterAlphaGivesTheWettedFractionWhereFlowEnters) {
    store.setGravity({Vec3(0, -9.81, 0), 0.6});
    fields::CellField<double> alpha("alpha", *mesh, 0.3);
    fields::buildBoundary(alpha, Dict::parse(R"({"left": {"alpha": "stillWaterAlpha"},
        "right": {"alpha": "zeroGradient"}, "walls": {"alpha": "zeroGradient"}})", "case.json"), store);
    const Index left = mesh->findPatch("left");
    const Index start = mesh->patches()[left].start;
    const auto& Cf = mesh->geometry().Cf;
    auto expected = [&](Index f, double level) { return std::clamp((level - (Cf[f].y() - 0.125)) / 0.25, 0.0, 1.0); };
    for (Index i = 0; i < 4; ++i) phi[start + i] = -1.0;  // inflow
    phi[start + 3] = 1.0;                                   // the top face: outflow
    alpha.updateBoundary(0.0);
    alpha.correctBoundary();
    for (Index i = 0; i < 3; ++i) EXPECT_NEAR(alpha.boundary(left).values()[i], expected(start + i, 0.6), 1e-14) << i;
    EXPECT_DOUBLE_EQ(alpha.boundary(left).values()[3], 0.3);
    // The mesh has moved up by 0.2: the level is 0.4 in its coordinates.
    store.setGravity({Vec3(0, -9.81, 0), 0.4});
    alpha.updateBoundary(0.1);
    alpha.correctBoundary();
    for (Index i = 0; i < 3; ++i) EXPECT_NEAR(alpha.boundary(left).values()[i], expected(start + i, 0.4), 1e-14) << i;
}

TEST_F(BoundaryFixture, SymmetryRemovesTheNormalVelocity) {
    fields::CellField<Vec3> U("U", *mesh, Vec3(1, 2, 0));
    fields::buildBoundary(U, Dict::parse(R"({"left": {"U": "symmetry"}, "right": {"U": "slip"},
        "walls": {"U": "noSlip"}})", "case.json"), store);
    U.correctBoundary();
    const Vec3 onLeft = U.boundary(mesh->findPatch("left")).values()[0];  // normal -x
    EXPECT_TRUE(onLeft.isApprox(Vec3(0, 2, 0)));
    EXPECT_TRUE(U.boundary(mesh->findPatch("walls")).values()[0].isZero());
}

TEST_F(BoundaryFixture, EveryPatchNeedsACondition) {
    fields::CellField<double> alpha("alpha", *mesh, 0.0);
    EXPECT_THAT(errorOf([&] {
                    fields::buildBoundary(alpha, Dict::parse(R"({"left": {"alpha": "zeroGradient"}})", "case.json"),
                                          store);
                }),
                HasSubstr("missing condition for field \"alpha\" on patch \"right\""));
}

TEST_F(BoundaryFixture, VectorOnlyConditionsAreNotScalarOnes) {
    fields::CellField<double> alpha("alpha", *mesh, 0.0);
    EXPECT_THAT(errorOf([&] {
                    fields::buildBoundary(alpha, Dict::parse(R"({"left": {"alpha": "noSlip"}, "right": {"alpha":
                        "zeroGradient"}, "walls": {"alpha": "zeroGradient"}})", "case.json"), store);
                }),
                HasSubstr("unknown scalar boundary \"noSlip\""));
}

TEST_F(BoundaryFixture, SectionKeysMustBePatchesAndFields) {
    EXPECT_THAT(errorOf([&] {
                    fields::checkBoundarySection(Dict::parse(R"({"lefft": {}})", "case.json"), *mesh, {"alpha"});
                }),
                HasSubstr("did you mean \"left\""));
    EXPECT_THAT(errorOf([&] {
                    fields::checkBoundarySection(Dict::parse(R"({"left": {"alpah": "zeroGradient"}})", "case.json"),
                                                 *mesh, {"alpha"});
                }),
                HasSubstr("unknown field \"alpah\"; did you mean \"alpha\""));
}

}  // namespace
}  // namespace numels
