#include "DiffusionMeshes.hpp"
#include "DiffusionTestSupport.hpp"

#include "InputError.hpp"
#include "fvm/GradientScheme.hpp"
#include "registry/Catalogue.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace numels {
namespace {

using test::MeshKind;
using ::testing::HasSubstr;

std::unique_ptr<fvm::GradientScheme> makeGradient(const mesh::PolyMesh& mesh, const std::string& json) {
    return registry::Registry<fvm::GradientScheme>::instance().create({mesh}, Dict::parse(json, "case.json"));
}

/// Cell values and boundary face values of f.
struct Sampled {
    std::vector<double> cells, boundary;
    Sampled(const mesh::PolyMesh& mesh, const test::Function& f) : cells(test::cellValues(mesh, f)) {
        const auto faces = test::faceValues(mesh, f);
        boundary.assign(faces.begin() + mesh.nInternalFaces(), faces.end());
    }
};

std::vector<Vec3> gradientOf(const fvm::GradientScheme& scheme, const Sampled& s) {
    std::vector<Vec3> grad(scheme.mesh().nCells(), Vec3::Zero());
    scheme.gradient(s.cells, s.boundary, grad);
    return grad;
}

/// Largest |grad - exact(C)| over the cells, or over the cells with no boundary face but empty ones.
double maxError(const mesh::PolyMesh& mesh, const std::vector<Vec3>& grad, const std::function<Vec3(const Vec3&)>& exact,
                bool interiorOnly) {
    double e = 0;
    for (Index c = 0; c < mesh.nCells(); ++c) {
        bool interior = true;
        for (Index f : mesh.cellFaces()[c])
            if (f >= mesh.nInternalFaces() && mesh.patches()[mesh.patchOfFace(f)].type != mesh::PatchType::empty)
                interior = false;
        if (interiorOnly && !interior) continue;
        e = std::max(e, (grad[c] - exact(mesh.geometry().C[c])).norm());
    }
    return e;
}

const test::Function linear = [](const Vec3& x) { return 1.0 + 2.0 * x.x() - 3.0 * x.y(); };
const Vec3 linearGrad(2.0, -3.0, 0.0);

const double pi = std::numbers::pi;
const test::Function smooth = [](const Vec3& x) {
    return std::sin(pi * x.x()) * std::sin(pi * x.y()) + std::exp(x.x()) * std::cos(x.y());
};
Vec3 smoothGrad(const Vec3& x) {
    return {pi * std::cos(pi * x.x()) * std::sin(pi * x.y()) + std::exp(x.x()) * std::cos(x.y()),
            pi * std::sin(pi * x.x()) * std::cos(pi * x.y()) - std::exp(x.x()) * std::sin(x.y()), 0.0};
}

class GradientSchemeOnMesh : public ::testing::TestWithParam<MeshKind> {};

TEST_P(GradientSchemeOnMesh, LeastSquaresIsExactForALinearField) {
    const auto mesh = test::makeMesh(GetParam(), 8);
    const auto grad = gradientOf(*makeGradient(*mesh, R"("leastSquares")"), Sampled(*mesh, linear));
    EXPECT_LT(maxError(*mesh, grad, [](const Vec3&) { return linearGrad; }, false), 1e-10);
}

TEST_P(GradientSchemeOnMesh, GaussIsExactForALinearFieldUnlessFacesAreSkewed) {
    const auto mesh = test::makeMesh(GetParam(), 8);
    const auto grad = gradientOf(*makeGradient(*mesh, R"("Gauss")"), Sampled(*mesh, linear));
    const double error = maxError(*mesh, grad, [](const Vec3&) { return linearGrad; }, false);
    // Orthogonal and parallelogram cells have face centres halfway between
    // the cell centres; the distorted mesh does not (skewness).
    if (GetParam() == MeshKind::distorted)
        EXPECT_LT(error, 0.1 * linearGrad.norm());
    else
        EXPECT_LT(error, 1e-10);
}

TEST_P(GradientSchemeOnMesh, SecondOrderForASmoothFieldInTheInterior) {
    for (const char* name : {"Gauss", "leastSquares"}) {
        SCOPED_TRACE(name);
        std::vector<double> errors;
        for (int n : {16, 32, 64}) {
            const auto mesh = test::makeMesh(GetParam(), n);
            const auto grad = gradientOf(*makeGradient(*mesh, "\"" + std::string(name) + "\""), Sampled(*mesh, smooth));
            errors.push_back(maxError(*mesh, grad, smoothGrad, true));
        }
        RecordProperty(std::string(name) + "Order", std::to_string(test::order(errors[1], errors[2])));
        EXPECT_GE(test::order(errors[1], errors[2]), GetParam() == MeshKind::distorted ? 0.9 : 1.8);
    }
}

INSTANTIATE_TEST_SUITE_P(Meshes, GradientSchemeOnMesh,
                         ::testing::Values(MeshKind::orthogonal, MeshKind::skewed, MeshKind::distorted),
                         [](const auto& testInfo) { return test::toString(testInfo.param); });

TEST(GradientScheme, LeastSquaresIsExactForALinearFieldOnADistorted3dMesh) {
    const auto mesh = test::distortedCube(5);
    const test::Function f = [](const Vec3& x) { return 0.5 - x.x() + 2.0 * x.y() + 4.0 * x.z(); };
    const auto grad = gradientOf(*makeGradient(*mesh, R"("leastSquares")"), Sampled(*mesh, f));
    EXPECT_LT(maxError(*mesh, grad, [](const Vec3&) { return Vec3(-1.0, 2.0, 4.0); }, false), 1e-10);
}

TEST(GradientScheme, TwoDimensionalMeshesGiveNoNormalComponent) {
    const auto mesh = test::distortedSquare(8);
    const Index empty = mesh->findPatch("frontAndBack");
    const auto& patch = mesh->patches()[empty];
    for (const char* name : {"Gauss", "leastSquares"}) {
        SCOPED_TRACE(name);
        const auto scheme = makeGradient(*mesh, "\"" + std::string(name) + "\"");
        Sampled s(*mesh, smooth);
        const auto clean = gradientOf(*scheme, s);
        // Whatever the empty faces carry, it must not enter the gradient.
        for (Index i = 0; i < patch.size; ++i) s.boundary[patch.start - mesh->nInternalFaces() + i] = 10.0 * i;
        const auto grad = gradientOf(*scheme, s);
        for (Index c = 0; c < mesh->nCells(); ++c) {
            EXPECT_EQ(grad[c].z(), 0.0);
            EXPECT_NEAR((grad[c] - clean[c]).norm(), 0.0, 1e-12 * clean[c].norm() + 1e-12);
        }
    }
}

TEST(GradientScheme, GradientOfAFieldUsesItsBoundaryValues) {
    const auto mesh = test::parallelogram(6);
    const auto phi = test::makeField(*mesh, linear);
    for (Index c = 0; c < mesh->nCells(); ++c) (*phi)[c] = linear(mesh->geometry().C[c]);
    std::vector<Vec3> grad(mesh->nCells());
    makeGradient(*mesh, R"("leastSquares")")->gradientOf(*phi, grad);
    for (const Vec3& g : grad) EXPECT_LT((g - linearGrad).norm(), 1e-10);
}

TEST(GradientScheme, MismatchedSizesAreAProgrammingError) {
    const auto mesh = test::unitSquare(4);
    const auto scheme = makeGradient(*mesh, R"("Gauss")");
    std::vector<double> phi(mesh->nCells()), boundary(3);
    std::vector<Vec3> grad(mesh->nCells());
    EXPECT_THROW(scheme->gradient(phi, boundary, grad), std::invalid_argument);
}

TEST(GradientScheme, CreatedByNameOrObjectAsTheNamedScheme) {
    // On the distorted mesh least squares is exact for a linear field and
    // Gauss is not (skewed faces): the two names give the two schemes.
    const auto mesh = test::distortedSquare(8);
    const Sampled s(*mesh, linear);
    std::vector<double> errors;
    for (const char* name : {"Gauss", "leastSquares"}) {
        SCOPED_TRACE(name);
        EXPECT_TRUE(registry::Registry<fvm::GradientScheme>::instance().has(name));
        const auto byName = gradientOf(*makeGradient(*mesh, "\"" + std::string(name) + "\""), s);
        const auto byObject = gradientOf(*makeGradient(*mesh, R"({"type": ")" + std::string(name) + "\"}"), s);
        EXPECT_EQ(byName, byObject);
        errors.push_back(maxError(*mesh, byName, [](const Vec3&) { return linearGrad; }, false));
    }
    EXPECT_GT(errors[0], 1e-3 * linearGrad.norm());
    EXPECT_LT(errors[1], 1e-10);
}

TEST(GradientScheme, ListedInTheCatalogue) {
    const auto& families = registry::Catalogue::instance().families();
    ASSERT_TRUE(families.count("gradient"));
    std::vector<std::string> names;
    for (const auto& e : families.at("gradient").variants.at("")()) names.push_back(e.name);
    EXPECT_THAT(names, ::testing::ElementsAre("Gauss", "leastSquares"));
}

TEST(GradientScheme, MisspeltNameListsTheValidNames) {
    const auto mesh = test::unitSquare(2);
    try {
        makeGradient(*mesh, R"("leastSqaures")");
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("unknown gradient \"leastSqaures\""));
        EXPECT_THAT(e.what(), HasSubstr("did you mean \"leastSquares\""));
        EXPECT_THAT(e.what(), HasSubstr("Gauss, leastSquares"));
    }
    EXPECT_THROW(makeGradient(*mesh, R"("gauss")"), InputError);
    EXPECT_THROW(makeGradient(*mesh, R"({"type": "Gauss", "limiter": 1})"), InputError);
}

}  // namespace
}  // namespace numels
