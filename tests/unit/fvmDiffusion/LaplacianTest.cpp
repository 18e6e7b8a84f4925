#include "DiffusionMeshes.hpp"
#include "DiffusionTestSupport.hpp"

#include "InputError.hpp"
#include "fvm/GradientScheme.hpp"
#include "fvm/Laplacian.hpp"
#include "mesh/MeshQuality.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

namespace numels {
namespace {

using fvm::NonOrthogonalCorrection;
using test::MeshKind;

struct Orders {
    std::vector<double> errors;
    bool converged = true;
    double coarse() const { return test::order(errors[0], errors[1]); }
    double fine() const { return test::order(errors[1], errors[2]); }
};

Orders measure(MeshKind kind, const test::Problem& problem, NonOrthogonalCorrection method,
               const std::string& gradient, bool gradientBoundary = true) {
    Orders o;
    for (int n : {16, 32, 64}) {
        const auto mesh = test::makeMesh(kind, n);
        const auto s = test::solveProblem(*mesh, problem, method, gradient, 400, gradientBoundary);
        o.errors.push_back(s.l2Error);
        o.converged = o.converged && s.converged;
    }
    return o;
}

struct OrderCase {
    MeshKind mesh;
    NonOrthogonalCorrection method;
    const char* gradient;
};

class LaplacianOrder : public ::testing::TestWithParam<OrderCase> {};

TEST_P(LaplacianOrder, ManufacturedSolutionConvergesAtSecondOrder) {
    const auto& c = GetParam();
    const Orders o = measure(c.mesh, test::sineProblem(), c.method, c.gradient);
    RecordProperty("errors", std::to_string(o.errors[0]) + " " + std::to_string(o.errors[1]) + " " +
                                 std::to_string(o.errors[2]));
    RecordProperty("orders", std::to_string(o.coarse()) + " " + std::to_string(o.fine()));
    EXPECT_TRUE(o.converged);
    EXPECT_GE(o.coarse(), 1.8);
    EXPECT_GE(o.fine(), 1.8);
}

std::vector<OrderCase> orderCases() {
    std::vector<OrderCase> out;
    for (const char* gradient : {"Gauss", "leastSquares"}) {
        for (auto mesh : {MeshKind::orthogonal, MeshKind::skewed, MeshKind::distorted})
            out.push_back({mesh, NonOrthogonalCorrection::overRelaxed, gradient});
        // Their deferred correctors diverge on the 45-degree mesh (below);
        // minimumCorrection's still creep after 400 correctors at 34 degrees.
        for (auto mesh : {MeshKind::orthogonal, MeshKind::distorted})
            out.push_back({mesh, NonOrthogonalCorrection::orthogonalCorrection, gradient});
        out.push_back({MeshKind::orthogonal, NonOrthogonalCorrection::minimumCorrection, gradient});
    }
    return out;
}

INSTANTIATE_TEST_SUITE_P(Meshes, LaplacianOrder, ::testing::ValuesIn(orderCases()), [](const auto& testInfo) {
    return test::toString(testInfo.param.mesh) + "_" + fvm::toString(testInfo.param.method) + "_" + testInfo.param.gradient;
});

TEST(Laplacian, UncorrectedDiffusionIsWrongOnTheSkewedMesh) {
    const Orders none = measure(MeshKind::skewed, test::sineProblem(), NonOrthogonalCorrection::none, "Gauss");
    RecordProperty("noneErrors", std::to_string(none.errors[0]) + " " + std::to_string(none.errors[1]) + " " +
                                     std::to_string(none.errors[2]));
    EXPECT_LT(none.fine(), 1.0);
    EXPECT_GT(none.errors[2], 1e-2);
    const Orders corrected =
        measure(MeshKind::skewed, test::sineProblem(), NonOrthogonalCorrection::overRelaxed, "Gauss");
    EXPECT_GE(corrected.fine(), 1.8);
    EXPECT_LT(corrected.errors[2], 0.05 * none.errors[2]);
}

TEST(Laplacian, UncorrectedDiffusionIsSecondOrderOnTheOrthogonalMesh) {
    const Orders o = measure(MeshKind::orthogonal, test::sineProblem(), NonOrthogonalCorrection::none, "Gauss");
    EXPECT_GE(o.fine(), 1.8);
}

TEST(Laplacian, VariableGammaIsSecondOrderOnTheDistortedMesh) {
    const Orders o =
        measure(MeshKind::distorted, test::variableGammaProblem(), NonOrthogonalCorrection::overRelaxed, "Gauss");
    RecordProperty("orders", std::to_string(o.coarse()) + " " + std::to_string(o.fine()));
    EXPECT_TRUE(o.converged);
    EXPECT_GE(o.fine(), 1.8);
}

TEST(Laplacian, ZeroGradientWallsAreSecondOrderOnTheOrthogonalMesh) {
    const Orders o =
        measure(MeshKind::orthogonal, test::neumannProblem(), NonOrthogonalCorrection::overRelaxed, "Gauss");
    EXPECT_GE(o.fine(), 1.8);
}

TEST(Laplacian, ZeroGradientWallsOfNonOrthogonalCellsLoseAnOrderWithoutTheGradient) {
    // zeroGradient from the cell value alone (correctBoundary) gives phi_b =
    // phi_P at the face centre: off by grad(phi) . (d - (n . d) n), O(h), where
    // the wall cells are sheared, and the gradient of the wall cells (hence the
    // correction) is O(1) wrong there; the error tends to first order (16-128:
    // orders 1.9, 1.5, 1.1).
    const Orders o = measure(MeshKind::distorted, test::neumannProblem(), NonOrthogonalCorrection::overRelaxed,
                             "Gauss", false);
    RecordProperty("orders", std::to_string(o.coarse()) + " " + std::to_string(o.fine()));
    EXPECT_TRUE(o.converged);
    EXPECT_GE(o.fine(), 0.9);
    EXPECT_LT(o.errors[2], 1e-3);
    EXPECT_LT(o.fine(), 1.7);
}

struct ZeroGradientCase {
    const char* name;
    test::Problem (*problem)();
    const char* gradient;
};

class ZeroGradientOrder : public ::testing::TestWithParam<ZeroGradientCase> {};

TEST_P(ZeroGradientOrder, DistortedWallCellsStaySecondOrderWithTheGradient) {
    // phi_b = phi_P + grad(phi)_P . t (CellField::correctBoundaryWithGradient)
    // restores second order; without the gradient the same case is below 1.8.
    const auto& c = GetParam();
    const Orders with = measure(MeshKind::distorted, c.problem(), NonOrthogonalCorrection::overRelaxed, c.gradient);
    const Orders without =
        measure(MeshKind::distorted, c.problem(), NonOrthogonalCorrection::overRelaxed, c.gradient, false);
    RecordProperty("orders", std::to_string(with.coarse()) + " " + std::to_string(with.fine()));
    RecordProperty("ordersWithoutGradient", std::to_string(without.coarse()) + " " + std::to_string(without.fine()));
    RecordProperty("errors", std::to_string(with.errors[0]) + " " + std::to_string(with.errors[1]) + " " +
                                 std::to_string(with.errors[2]));
    RecordProperty("errorsWithoutGradient", std::to_string(without.errors[0]) + " " +
                                                std::to_string(without.errors[1]) + " " +
                                                std::to_string(without.errors[2]));
    EXPECT_TRUE(with.converged);
    EXPECT_GE(with.coarse(), 1.8);
    EXPECT_GE(with.fine(), 1.8);
    EXPECT_LT(with.errors[2], without.errors[2]);
}

INSTANTIATE_TEST_SUITE_P(Problems, ZeroGradientOrder,
                         ::testing::Values(ZeroGradientCase{"cosCos_Gauss", test::cosineNeumannProblem, "Gauss"},
                                           ZeroGradientCase{"cosExp_Gauss", test::neumannProblem, "Gauss"},
                                           ZeroGradientCase{"cosCos_leastSquares", test::cosineNeumannProblem,
                                                            "leastSquares"}),
                         [](const auto& testInfo) { return std::string(testInfo.param.name); });

TEST(Laplacian, OnlyOverRelaxedCorrectorsConvergeAt45Degrees) {
    // The implicit part of minimumCorrection and orthogonalCorrection is too
    // weak for the explicit rest: the deferred iteration amplifies it.
    const auto mesh = test::parallelogram(16);
    for (auto method : {NonOrthogonalCorrection::minimumCorrection, NonOrthogonalCorrection::orthogonalCorrection}) {
        SCOPED_TRACE(fvm::toString(method));
        EXPECT_FALSE(test::solveProblem(*mesh, test::sineProblem(), method, "Gauss", 100).converged);
    }
    const auto s = test::solveProblem(*mesh, test::sineProblem(), NonOrthogonalCorrection::overRelaxed, "Gauss", 100);
    EXPECT_TRUE(s.converged);
    EXPECT_LT(s.correctors, 60);
}

TEST(Laplacian, DistortedMeshIsMoreThan30DegreesNonOrthogonal) {
    for (int n : {16, 32, 64}) {
        const auto report = mesh::checkQuality(*test::distortedSquare(n));
        RecordProperty("maxNonOrthogonality" + std::to_string(n), std::to_string(report.maxNonOrthogonality));
        EXPECT_GE(report.maxNonOrthogonality, 30.0);
        EXPECT_TRUE(report.errors.empty());
    }
    EXPECT_NEAR(mesh::checkQuality(*test::parallelogram(8)).maxNonOrthogonality, 45.0, 1e-6);
}

/// A diffusion operator and a field with a random interior on the distorted mesh.
struct OperatorFixture : ::testing::Test {
    std::unique_ptr<mesh::PolyMesh> mesh = test::distortedSquare(8);
    std::unique_ptr<fvm::GradientScheme> gradient = registry::Registry<fvm::GradientScheme>::instance().create({*mesh}, Dict::parse(R"("leastSquares")", "x"));
    test::Problem problem = test::variableGammaProblem();
    std::vector<double> gamma = test::faceValues(*mesh, problem.gamma);
    std::unique_ptr<fields::CellField<double>> phi = test::makeField(*mesh, problem.exact, {"right"});
    void SetUp() override {
        std::mt19937 random(7);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (Index c = 0; c < mesh->nCells(); ++c) (*phi)[c] = u(random);
        phi->correctBoundary();
    }
    fvm::LduSystem assembled(const fvm::Laplacian& lap, double scale = 1.0) const {
        fvm::LduSystem eq;
        eq.resize(mesh->nCells(), mesh->nInternalFaces());
        lap.assemble(gamma, *phi, eq, scale);
        return eq;
    }
    /// (A phi - source) per cell.
    std::vector<double> residual(const fvm::LduSystem& eq) const {
        std::vector<double> r(mesh->nCells());
        for (Index c = 0; c < mesh->nCells(); ++c) r[c] = eq.diag[c] * (*phi)[c] - eq.source[c];
        for (Index f = 0; f < mesh->nInternalFaces(); ++f) {
            r[mesh->owner()[f]] += eq.upper[f] * (*phi)[mesh->neighbour()[f]];
            r[mesh->neighbour()[f]] += eq.lower[f] * (*phi)[mesh->owner()[f]];
        }
        return r;
    }
};

TEST_F(OperatorFixture, AssembledAndExplicitFormsAgree) {
    for (auto method : {NonOrthogonalCorrection::none, NonOrthogonalCorrection::minimumCorrection,
                        NonOrthogonalCorrection::orthogonalCorrection, NonOrthogonalCorrection::overRelaxed}) {
        SCOPED_TRACE(fvm::toString(method));
        const fvm::Laplacian lap(*mesh, method, *gradient);
        const auto r = residual(assembled(lap, 0.5));
        std::vector<double> div(mesh->nCells());
        lap.apply(gamma, *phi, div);
        for (Index c = 0; c < mesh->nCells(); ++c) EXPECT_NEAR(r[c], -0.5 * div[c], 1e-12 * (1 + std::abs(div[c])));
    }
}

TEST_F(OperatorFixture, MatrixIsSymmetricWithAPositiveDiagonal) {
    const fvm::Laplacian lap(*mesh, NonOrthogonalCorrection::overRelaxed, *gradient);
    const auto eq = assembled(lap);
    EXPECT_TRUE(eq.symmetric());
    for (Index c = 0; c < mesh->nCells(); ++c) EXPECT_GT(eq.diag[c], 0.0);
    for (double u : eq.upper) EXPECT_LT(u, 0.0);
}

TEST_F(OperatorFixture, InternalFluxesCancelWithZeroGradientAllRound) {
    const auto closed = test::makeField(*mesh, problem.exact, {"left", "right", "bottom", "top"});
    std::copy(phi->values().begin(), phi->values().end(), closed->data().begin());
    closed->correctBoundary();
    const fvm::Laplacian lap(*mesh, NonOrthogonalCorrection::overRelaxed, *gradient);
    std::vector<double> div(mesh->nCells());
    lap.apply(gamma, *closed, div);
    double sum = 0, size = 0;
    for (double v : div) {
        sum += v;
        size += std::abs(v);
    }
    EXPECT_NEAR(sum, 0.0, 1e-12 * size);
}

TEST_F(OperatorFixture, CorrectionIsTheDifferenceOfTwoAssemblies) {
    const fvm::Laplacian lap(*mesh, NonOrthogonalCorrection::overRelaxed, *gradient);
    fvm::LduSystem implicitOnly;
    implicitOnly.resize(mesh->nCells(), mesh->nInternalFaces());
    lap.assembleImplicit(gamma, *phi, implicitOnly);
    std::vector<Vec3> grad(mesh->nCells());
    gradient->gradientOf(*phi, grad);
    std::vector<double> source = implicitOnly.source;
    lap.addCorrection(gamma, *phi, grad, source);
    const auto full = assembled(lap);
    EXPECT_EQ(full.diag, implicitOnly.diag);
    for (Index c = 0; c < mesh->nCells(); ++c) EXPECT_NEAR(full.source[c], source[c], 1e-14 * (1 + std::abs(source[c])));
}

TEST_F(OperatorFixture, WrongSizesAreAProgrammingError) {
    const fvm::Laplacian lap(*mesh, NonOrthogonalCorrection::overRelaxed, *gradient);
    fvm::LduSystem eq;
    eq.resize(mesh->nCells(), mesh->nInternalFaces());
    const std::vector<double> shortGamma(mesh->nInternalFaces(), 1.0);
    EXPECT_THROW(lap.assemble(shortGamma, *phi, eq), std::invalid_argument);
    fvm::LduSystem unsized;
    EXPECT_THROW(lap.assemble(gamma, *phi, unsized), std::invalid_argument);
}

TEST(NonOrthogonalSplit, DeltaPlusKIsTheAreaVector) {
    const auto mesh = test::parallelogram(4);
    const auto& g = mesh->geometry();
    // Every internal face is at 45 degrees: |Delta| = |S| cos, |S|, |S| / cos.
    const double c = std::sqrt(0.5);
    for (auto [method, ratio] : {std::pair{NonOrthogonalCorrection::minimumCorrection, c},
                                 std::pair{NonOrthogonalCorrection::orthogonalCorrection, 1.0},
                                 std::pair{NonOrthogonalCorrection::overRelaxed, 1.0 / c}}) {
        SCOPED_TRACE(fvm::toString(method));
        const fvm::NonOrthogonalSplit split(*mesh, method);
        for (Index f = 0; f < mesh->nInternalFaces(); ++f) {
            const Vec3 delta = split.implicitCoeffs()[f] * g.d[f];
            EXPECT_LT((delta + split.correctionVectors()[f] - g.Sf[f]).norm(), 1e-12 * g.magSf[f]);
            EXPECT_NEAR(delta.norm(), ratio * g.magSf[f], 1e-12 * g.magSf[f]);
        }
    }
    const fvm::NonOrthogonalSplit none(*mesh, NonOrthogonalCorrection::none);
    EXPECT_FALSE(none.corrects());
    for (const Vec3& k : none.correctionVectors()) EXPECT_TRUE(k.isZero());
    for (Index f = 0; f < mesh->nInternalFaces(); ++f)
        EXPECT_NEAR(none.implicitCoeffs()[f] * g.d[f].norm(), g.magSf[f] / c, 1e-12 * g.magSf[f]);
}

TEST(NonOrthogonalSplit, NothingToCorrectOnAnOrthogonalMesh) {
    const auto mesh = test::unitSquare(4);
    const fvm::NonOrthogonalSplit split(*mesh, NonOrthogonalCorrection::overRelaxed);
    for (const Vec3& k : split.correctionVectors()) EXPECT_LT(k.norm(), 1e-12);
}

TEST(NonOrthogonalCorrection, ReadFromTheSchemesWithOverRelaxedAsDefault) {
    EXPECT_EQ(fvm::readNonOrthogonalCorrection(Dict::parse("{}", "case.json")), NonOrthogonalCorrection::overRelaxed);
    for (const auto& name : fvm::nonOrthogonalCorrectionNames()) {
        SCOPED_TRACE(name);
        const auto m = fvm::readNonOrthogonalCorrection(
            Dict::parse(R"({"nonOrthogonalCorrection": ")" + name + "\"}", "case.json"));
        EXPECT_EQ(fvm::toString(m), name);
    }
}

TEST(NonOrthogonalCorrection, MisspeltNameSaysWhereAndSuggests) {
    const Dict schemes = Dict::parse(R"({"nonOrthogonalCorrection": "overrelaxed"})", "case.json");
    std::string message;
    try {
        fvm::readNonOrthogonalCorrection(schemes);
    } catch (const InputError& e) {
        message = e.what();
    }
    EXPECT_THAT(message, ::testing::HasSubstr("nonOrthogonalCorrection: unknown non-orthogonal correction"));
    EXPECT_THAT(message, ::testing::HasSubstr("did you mean \"overRelaxed\""));
    EXPECT_THAT(message, ::testing::HasSubstr("minimumCorrection, none, orthogonalCorrection, overRelaxed"));

    ParamSpec spec;
    fvm::declareNonOrthogonalCorrection(spec);
    EXPECT_THROW(schemes.validated(spec, "schemes"), InputError);
    const Dict filled = Dict::parse("{}", "case.json").validated(spec, "schemes");
    EXPECT_EQ(filled.get<std::string>("nonOrthogonalCorrection"), "overRelaxed");
}

}  // namespace
}  // namespace numels
