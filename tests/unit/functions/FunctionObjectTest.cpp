#include "FieldTestSupport.hpp"
#include "FunctionTestSupport.hpp"

#include "InputError.hpp"
#include "algorithm/FunctionObject.hpp"
#include "fields/BoundaryBuilder.hpp"
#include "fields/CellLocator.hpp"
#include "linear/LinearSolver.hpp"
#include "mesh/PolyMesh.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

namespace numels {
namespace {

using testing::HasSubstr;
namespace fs = std::filesystem;

struct FunctionFixture : testing::Test {
    std::unique_ptr<mesh::PolyMesh> mesh = test::unitSquare(10);
    fields::FieldStore store;
    fields::CellField<double> phi{"phi", *mesh, 0.0};
    fs::path dir = fs::temp_directory_path() / ("numels-functions-" + std::to_string(::getpid()));

    void SetUp() override {
        // A linear field: the gradient-corrected samples reproduce it inside the mesh.
        for (Index c = 0; c < mesh->nCells(); ++c) phi[c] = 2 * mesh->geometry().C[c].x() + 3 * mesh->geometry().C[c].y();
        fields::buildBoundary(phi, Dict::parse(R"({"left": {"phi": "zeroGradient"}, "right": {"phi": "zeroGradient"},
            "walls": {"phi": "zeroGradient"}})", "case.json"), store);
        phi.correctBoundary();
        store.addScalar("phi", &phi);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::unique_ptr<algorithm::FunctionObject> make(const std::string& json) {
        return test::makeFunction(*mesh, store, dir, json);
    }
    std::string errorOf(const std::string& json) { return test::functionError(*mesh, store, dir, json); }
};

TEST_F(FunctionFixture, LocatorFindsTheContainingCell) {
    const Index c = fields::findCell(*mesh, Vec3(0.55, 0.25, 0.05));
    ASSERT_GE(c, 0);
    EXPECT_NEAR(mesh->geometry().C[c].x(), 0.55, 1e-12);
    EXPECT_NEAR(mesh->geometry().C[c].y(), 0.25, 1e-12);
    EXPECT_EQ(fields::findCell(*mesh, Vec3(1.5, 0.5, 0.05)), -1);
}

TEST_F(FunctionFixture, ProbesWriteOneRowAStepWithGradientCorrectedValues) {
    auto probes = make(R"({"type": "probes", "name": "p", "fields": ["phi"], "points": [[0.42, 0.37, 0.05]]})");
    probes->execute(0.0, true);
    probes->execute(0.1, false);
    probes.reset();
    std::ifstream in(dir / "history" / "p.csv");
    std::string header, row0, row1;
    std::getline(in, header);
    std::getline(in, row0);
    std::getline(in, row1);
    EXPECT_EQ(header, "t [s],phi@0");
    EXPECT_NEAR(std::stod(row1.substr(row1.find(',') + 1)), 2 * 0.42 + 3 * 0.37, 1e-12);
}

// The value a probe reads at `x` with an interpolation.
double probeValue(FunctionFixture& fx, const std::string& interpolation, const Vec3& x) {
    auto probes = fx.make(R"({"type": "probes", "name": "q", "fields": ["phi"], "interpolation": ")" + interpolation +
                          R"(", "points": [[)" + std::to_string(x.x()) + "," + std::to_string(x.y()) + ",0.05]]}");
    probes->execute(0.0, true);
    probes.reset();
    std::ifstream in(fx.dir / "history" / "q.csv");
    std::string header, row;
    std::getline(in, header);
    std::getline(in, row);
    return std::stod(row.substr(row.find(',') + 1));
}

TEST_F(FunctionFixture, LimitedInterpolationStaysWithinTheNeighbouringCells) {
    // A step from 0 to 1 across x = 0.5 (a volume fraction's interface): the
    // linear sample overshoots beside the step, the limited one does not.
    for (Index c = 0; c < mesh->nCells(); ++c) phi[c] = mesh->geometry().C[c].x() < 0.5 ? 1.0 : 0.0;
    phi.correctBoundary();
    const double linear = probeValue(*this, "linear", Vec3(0.42, 0.25, 0.05));
    const double limited = probeValue(*this, "limited", Vec3(0.42, 0.25, 0.05));
    const double cell = probeValue(*this, "cell", Vec3(0.42, 0.25, 0.05));
    EXPECT_GT(linear, 1.0);  // the cell centre is at 0.45: the gradient extrapolates past 1
    EXPECT_LE(limited, 1.0);
    EXPECT_GE(limited, 0.0);
    EXPECT_EQ(cell, 1.0);
}

TEST_F(FunctionFixture, LimitedInterpolationIsLinearWhereTheFieldIsSmooth) {
    EXPECT_NEAR(probeValue(*this, "limited", Vec3(0.42, 0.37, 0.05)), 2 * 0.42 + 3 * 0.37, 1e-12);
}

TEST_F(FunctionFixture, ResidualsWriteTheLatestSolveOfEachEquation) {
    linear::SolveStats p{7, 0.5, 2e-9, true};
    store.addSolveStats("p", &p);
    auto residuals = make(R"({"type": "residuals", "name": "residuals"})");
    residuals->execute(0.1, false);
    p = {3, 0.25, 1e-10, true};
    residuals->execute(0.2, false);
    residuals.reset();
    std::ifstream in(dir / "history" / "residuals.csv");
    std::string header, row0, row1;
    std::getline(in, header);
    std::getline(in, row0);
    std::getline(in, row1);
    EXPECT_EQ(header, "t [s],p iterations,p initial residual,p final residual");
    EXPECT_THAT(row1, HasSubstr(",3,0.25,1e-10"));
    EXPECT_THAT(errorOf(R"({"type": "residuals", "name": "r", "equations": ["U"]})"),
                HasSubstr("no solved equation \"U\""));
}

TEST_F(FunctionFixture, LineSampleWritesAFilePerWriteTime) {
    auto line = make(R"({"type": "lineSample", "name": "l", "fields": ["phi"], "start": [0.3, 0.3, 0.05],
                         "end": [0.7, 0.7, 0.05], "nPoints": 5})");
    line->execute(0.5, false);
    EXPECT_FALSE(fs::exists(dir / "l"));
    line->execute(1.0, true);
    std::ifstream in(dir / "l" / "l_1.csv");
    std::string header, row;
    std::getline(in, header);
    EXPECT_EQ(header, "distance [m],x [m],y [m],z [m],phi");
    int rows = 0;
    while (std::getline(in, row)) {
        const double value = std::stod(row.substr(row.rfind(',') + 1));
        const double s = 0.3 + 0.1 * rows;
        EXPECT_NEAR(value, 5 * s, 1e-8);
        ++rows;
    }
    EXPECT_EQ(rows, 5);
}

TEST_F(FunctionFixture, BadPointsAndFieldsAreNamed) {
    EXPECT_THAT(errorOf(R"({"type": "probes", "name": "p", "fields": ["phi"], "points": [[2, 0.5, 0.05]]})"),
                HasSubstr("point 0 (2.000000, 0.500000, 0.050000) is outside the mesh"));
    EXPECT_THAT(errorOf(R"({"type": "probes", "name": "p", "fields": ["ph"], "points": [[0.5, 0.5, 0.05]]})"),
                HasSubstr("no field \"ph\"; did you mean \"phi\""));
    EXPECT_THAT(errorOf(R"({"type": "probes", "fields": ["phi"], "points": [[0.5, 0.5, 0.05]]})"),
                HasSubstr("missing required key \"name\""));
}

}  // namespace
}  // namespace numels
