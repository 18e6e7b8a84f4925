// zeroGradient's face value with the cell gradient (evaluateWithGradient,
// CellField::correctBoundaryWithGradient): phi_P + grad_P . t with t the
// offset of the face centre from the cell centre along the face, so that a
// field varying along the wall is exact there and the normal gradient stays zero.
#include "DiffusionMeshes.hpp"
#include "DiffusionTestSupport.hpp"

#include "fields/CellField.hpp"
#include "fields/FieldStore.hpp"

#include <gtest/gtest.h>

namespace numels {
namespace {

// phi = 2 y: changes along the left wall (x = 0, n = -x) only, so that zero
// normal gradient holds and the face value can be exact.
const Vec3 twiceYGradient(0.0, 2.0, 0.0);
double twiceY(const Vec3& x) { return twiceYGradient.dot(x); }

struct ZeroGradientFixture : ::testing::Test {
    std::unique_ptr<mesh::PolyMesh> mesh = test::distortedSquare(8);
    Index left = mesh->findPatch("left");
    std::unique_ptr<fields::CellField<double>> phi = test::makeField(*mesh, twiceY, {"left"});
    std::vector<Vec3> grad = std::vector<Vec3>(mesh->nCells(), twiceYGradient);
    void SetUp() override {
        const auto values = test::cellValues(*mesh, twiceY);
        std::copy(values.begin(), values.end(), phi->data().begin());
    }
    /// Largest |face value - phi(C_f)| on the left wall.
    double wallError() const {
        const auto& patch = mesh->patches()[left];
        double e = 0;
        for (Index i = 0; i < patch.size; ++i)
            e = std::max(e, std::abs(phi->boundary(left).values()[i] - twiceY(mesh->geometry().Cf[patch.start + i])));
        return e;
    }
};

TEST_F(ZeroGradientFixture, TangentialGradientMakesAWallVaryingFieldExact) {
    phi->correctBoundary();
    const double cellValueOnly = wallError();
    phi->correctBoundaryWithGradient(grad);
    const double withGradient = wallError();
    RecordProperty("wallErrors", std::to_string(cellValueOnly) + " " + std::to_string(withGradient));
    EXPECT_GT(cellValueOnly, 1e-3);  // the wall cells are sheared: phi_P is off along the wall
    EXPECT_LT(withGradient, 1e-14);
    // And back: plain evaluation forgets the gradient.
    phi->correctBoundary();
    EXPECT_NEAR(wallError(), cellValueOnly, 1e-15);
}

TEST_F(ZeroGradientFixture, CoefficientsGiveTheCorrectedValueAndNoNormalGradient) {
    phi->correctBoundaryWithGradient(grad);
    const auto& condition = phi->boundary(left);
    const auto& patch = mesh->patches()[left];
    std::vector<double> vi(patch.size), vb(patch.size), gi(patch.size), gb(patch.size);
    condition.valueCoeffs(vi, vb);
    condition.gradientCoeffs(gi, gb);
    for (Index i = 0; i < patch.size; ++i) {
        const double phiP = (*phi)[mesh->owner()[patch.start + i]];
        EXPECT_NEAR(vi[i] * phiP + vb[i], condition.values()[i], 1e-15);
        EXPECT_EQ(gi[i], 0.0);
        EXPECT_EQ(gb[i], 0.0);
    }
}

TEST(ZeroGradient, VectorFieldUsesTheTransposedGradient) {
    // u = (3 y, -y, 2 y): G(i, j) = d u_j / d x_i has the row (3, -1, 2) for i = y.
    const auto mesh = test::distortedSquare(8);
    const auto u = [](const Vec3& x) { return Vec3(3 * x.y(), -x.y(), 2 * x.y()); };
    static fields::FieldStore store;
    fields::CellField<Vec3> U("U", *mesh, Vec3::Zero());
    const auto& conditions = registry::Registry<fields::PatchField<Vec3>>::instance();
    for (Index p = 0; p < static_cast<Index>(mesh->patches().size()); ++p) {
        const bool empty = mesh->patches()[p].type == mesh::PatchType::empty;
        U.setBoundary(p, conditions.create({*mesh, p, "U", store},
                                           Dict::parse(empty ? R"("empty")" : R"("zeroGradient")", "case.json")));
    }
    for (Index c = 0; c < mesh->nCells(); ++c) U[c] = u(mesh->geometry().C[c]);
    Mat3 G = Mat3::Zero();
    G.row(1) = Vec3(3, -1, 2).transpose();
    const std::vector<Mat3> grad(mesh->nCells(), G);
    U.correctBoundaryWithGradient(grad);
    const Index left = mesh->findPatch("left");
    const auto& patch = mesh->patches()[left];
    for (Index i = 0; i < patch.size; ++i)
        EXPECT_LT((U.boundary(left).values()[i] - u(mesh->geometry().Cf[patch.start + i])).norm(), 1e-14);
    const std::vector<Mat3> tooFew(3, G);
    EXPECT_THROW(U.correctBoundaryWithGradient(tooFew), std::invalid_argument);
}

}  // namespace
}  // namespace numels
