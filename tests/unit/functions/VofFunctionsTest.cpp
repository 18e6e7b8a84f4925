// The function objects of a volume-fraction run: phaseVolume,
// interfaceFront and interfaceHeight, on fields set by exact regions.
#include "FieldTestSupport.hpp"
#include "FunctionTestSupport.hpp"
#include "MeshTestSupport.hpp"

#include "InputError.hpp"
#include "algorithm/FunctionObject.hpp"
#include "fields/BoundaryBuilder.hpp"
#include "fields/InitialValues.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace numels {
namespace {

using testing::HasSubstr;
namespace fs = std::filesystem;

struct VofFunctions : testing::Test {
    std::unique_ptr<mesh::PolyMesh> mesh = test::unitSquare(10);  // [0, 1]^2 x [0, 0.1], h = 0.1
    fields::FieldStore store;
    std::unique_ptr<fields::CellField<double>> alpha;
    fs::path dir = fs::temp_directory_path() / ("numels-vof-functions-" + std::to_string(::getpid()));

    void SetUp() override { useMesh(test::unitSquare(10), R"({"left": {"alpha": "zeroGradient"},
        "right": {"alpha": "zeroGradient"}, "walls": {"alpha": "zeroGradient"}})"); }
    void TearDown() override { fs::remove_all(dir); }
    void useMesh(std::unique_ptr<mesh::PolyMesh> m, const std::string& boundary) {
        mesh = std::move(m);
        alpha = std::make_unique<fields::CellField<double>>("alpha", *mesh, 0.0);
        fields::buildBoundary(*alpha, Dict::parse(boundary, "case.json"), store);
        store.addScalar("alpha", alpha.get());
    }
    void setAlpha(const std::string& regions) {
        fields::setInitialValues(*alpha, Dict::parse(R"({"value": 0, "regions": )" + regions + "}", "case.json"));
        alpha->correctBoundary();
    }
    std::unique_ptr<algorithm::FunctionObject> make(const std::string& json, std::optional<double> resumeAfter = {}) {
        return test::makeFunction(*mesh, store, dir, json, resumeAfter);
    }
    std::string errorOf(const std::string& json) { return test::functionError(*mesh, store, dir, json); }
    /// The rows of output/history/<name>.csv after its header, as numbers.
    std::vector<std::vector<double>> rows(const std::string& name, std::string* header = nullptr) const {
        std::ifstream in(dir / "history" / (name + ".csv"));
        std::string line;
        std::getline(in, line);
        if (header) *header = line;
        std::vector<std::vector<double>> out;
        while (std::getline(in, line)) {
            std::vector<double> row;
            std::stringstream cells(line);
            for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
            out.push_back(row);
        }
        return out;
    }
    /// One evaluation of a function object with a single value column.
    double once(const std::string& json) {
        make(json)->execute(0.0, true);
        return rows(Dict::parse(json, "f").get<std::string>("name")).back().at(1);
    }
};

std::string halfSpace(double x, double y, double nx, double ny) {
    std::ostringstream s;
    s.precision(17);
    s << R"({"type": "halfSpace", "point": [)" << x << "," << y << R"(, 0], "normal": [)" << nx << "," << ny
      << R"(, 0], "value": 1})";
    return s.str();
}

TEST_F(VofFunctions, PhaseVolumeSumsAlphaVAndItsChangeFromTheFirstStep) {
    setAlpha("[" + halfSpace(0, 0.37, 0, 1) + "]");
    auto water = make(R"({"type": "phaseVolume", "name": "water"})");
    water->execute(0.0, true);
    for (Index c = 0; c < alpha->size(); ++c) (*alpha)[c] *= 1.01;
    water->execute(0.1, false);
    water.reset();
    std::string header;
    const auto r = rows("water", &header);
    EXPECT_EQ(header, "t [s],alpha volume [m3],relative change");
    ASSERT_EQ(r.size(), 2u);
    EXPECT_NEAR(r[0][1], 0.037, 1e-14);  // y <= 0.37 of a 1 x 1 x 0.1 box
    EXPECT_EQ(r[0][2], 0.0);
    EXPECT_NEAR(r[1][1], 1.01 * 0.037, 1e-14);
    EXPECT_NEAR(r[1][2], 0.01, 1e-10);  // the history keeps 12 digits
}

TEST_F(VofFunctions, PhaseVolumeResumedKeepsTheFirstVolumeOfTheRunThatStopped) {
    setAlpha("[" + halfSpace(0, 0.5, 0, 1) + "]");
    auto water = make(R"({"type": "phaseVolume", "name": "water"})");
    for (double t : {0.0, 0.1, 0.2}) {
        water->execute(t, false);
        for (Index c = 0; c < alpha->size(); ++c) (*alpha)[c] *= 0.9;
    }
    water.reset();
    // Restarted from t = 0.1 (the row at 0.2 is dropped), alpha as it was then.
    setAlpha("[" + halfSpace(0, 0.5, 0, 1) + "]");
    for (Index c = 0; c < alpha->size(); ++c) (*alpha)[c] *= 0.81;
    make(R"({"type": "phaseVolume", "name": "water"})", 0.1)->execute(0.2, false);
    const auto r = rows("water");
    ASSERT_EQ(r.size(), 3u);
    EXPECT_NEAR(r[2][0], 0.2, 1e-12);
    EXPECT_NEAR(r[2][2], 0.81 - 1, 1e-10);  // against t = 0, not the restart
}

TEST_F(VofFunctions, PhaseVolumeNamesAMisspeltField) {
    EXPECT_THAT(errorOf(R"({"type": "phaseVolume", "name": "w", "field": "alpah"})"),
                HasSubstr("no field \"alpah\"; did you mean \"alpha\""));
}

TEST_F(VofFunctions, InterfaceFrontOfASharpStepIsWithinATenthOfACell) {
    // Exact fractions of water at x <= xf: the interpolation between the centres
    // puts the front within 0.0858 h of xf (at worst where the cut cell holds
    // 1/sqrt(2) or 1/4); the last centre of alpha >= 0.5 alone is up to h/2 off.
    const double h = 0.1;
    double worst = 0;
    for (int i = 0; i <= 20; ++i) {
        const double xf = 0.5 + i * h / 20;
        setAlpha("[" + halfSpace(xf, 0, 1, 0) + "]");
        worst = std::max(worst, std::abs(once(R"({"type": "interfaceFront", "name": "front"})") - xf));
    }
    EXPECT_LT(worst, 0.0858 * h + 1e-12);
    EXPECT_GT(worst, 0.08 * h);  // it is the interpolation's error, not zero
}

TEST_F(VofFunctions, InterfaceFrontOfALinearRampIsExact) {
    // alpha falls linearly by 0.3 a cell through 0.5 at x = 0.537: linear interpolation recovers it.
    const auto& C = mesh->geometry().C;
    for (Index c = 0; c < alpha->size(); ++c) (*alpha)[c] = std::clamp(0.5 - 3 * (C[c].x() - 0.537), 0.0, 1.0);
    alpha->correctBoundary();
    EXPECT_NEAR(once(R"({"type": "interfaceFront", "name": "front"})"), 0.537, 1e-12);
    // Water on the right, rising through 0.8 at x = 0.537: the front along -x is at s = -0.537.
    for (Index c = 0; c < alpha->size(); ++c) (*alpha)[c] = std::clamp(0.5 + 3 * (C[c].x() - 0.437), 0.0, 1.0);
    alpha->correctBoundary();
    EXPECT_NEAR(once(R"({"type": "interfaceFront", "name": "back", "direction": [-1, 0, 0], "threshold": 0.8})"),
                -0.537, 1e-12);
}

TEST_F(VofFunctions, InterfaceFrontIsTheFurthestReachOfRowsEndingInOneColumn) {
    // Two rows end in the column 0.5 < x < 0.6, with 0.6 and 0.8 of water:
    // the second reaches 0.55 + (0.8 - 0.5) / 0.8 * 0.1, whichever comes first.
    setAlpha(R"([{"type": "box", "min": [0, 0, -1], "max": [0.56, 0.1, 1], "value": 1},
                 {"type": "box", "min": [0, 0.1, -1], "max": [0.58, 0.2, 1], "value": 1}])");
    EXPECT_NEAR(once(R"({"type": "interfaceFront", "name": "front"})"), 0.5875, 1e-12);
}

TEST_F(VofFunctions, InterfaceFrontInABandSeesOnlyTheFloor) {
    // A surge on the floor (y < 0.2) to x = 0.6 under a jet (0.8 < y < 0.9) reaching x = 0.85.
    setAlpha(R"([{"type": "box", "min": [0, 0, -1], "max": [0.6, 0.2, 1], "value": 1},
                 {"type": "box", "min": [0, 0.8, -1], "max": [0.85, 0.9, 1], "value": 1}])");
    EXPECT_NEAR(once(R"({"type": "interfaceFront", "name": "all"})"), 0.85, 0.0858 * 0.1);
    EXPECT_NEAR(once(R"({"type": "interfaceFront", "name": "floor", "bandPoint": [0, 0, 0], "bandNormal": [0, 1, 0],
        "bandHalfWidth": 0.15})"),
                0.6, 1e-12);  // a face of the mesh: the cell ahead is empty, the last full
    EXPECT_THAT(errorOf(R"({"type": "interfaceFront", "name": "f", "bandPoint": [0, 0, 0], "bandNormal": [0, 1, 0]})"),
                HasSubstr("\"bandHalfWidth\" is missing"));
}

TEST_F(VofFunctions, InterfaceFrontWithoutWaterIsNotANumber) {
    EXPECT_TRUE(std::isnan(once(R"({"type": "interfaceFront", "name": "dry"})")));
}

TEST_F(VofFunctions, InterfaceHeightIsTheDepthOfALayerOnAnyGauge) {
    store.setGravity({Vec3(0, -9.81, 0), 0});
    setAlpha("[" + halfSpace(0, 0.437, 0, 1) + "]");
    // At a cell centre's x, on a face between two columns, and between them.
    make(R"({"type": "interfaceHeight", "name": "gauges", "points": [[0.25, 0.5, 0.05], [0.5, 0.9, 0.05],
        [0.73, 0.1, 0.05]]})")->execute(0.0, true);
    std::string header;
    const auto r = rows("gauges", &header);
    EXPECT_EQ(header, "t [s],h@0 [m],h@1 [m],h@2 [m]");
    for (int k = 1; k <= 3; ++k) EXPECT_NEAR(r[0][k], 0.437, 1e-12);
}

TEST_F(VofFunctions, InterfaceHeightOfASlopeIsItsHeightAtTheColumnCentre) {
    // y = 0.4 + 0.2 (x - 0.5): the cells the line at x = 0.73 crosses hold the
    // surface's mean over 0.7 <= x <= 0.8, its height at x = 0.75.
    store.setGravity({Vec3(0, -9.81, 0), 0});
    setAlpha("[" + halfSpace(0.5, 0.4, -0.2, 1) + "]");
    EXPECT_NEAR(once(R"({"type": "interfaceHeight", "name": "g", "points": [[0.73, 0.5, 0.05]]})"), 0.45, 1e-12);
}

TEST_F(VofFunctions, InterfaceHeightFollowsItsDirectionKey) {
    setAlpha("[" + halfSpace(0.3, 0, 1, 0) + "]");
    EXPECT_NEAR(once(R"({"type": "interfaceHeight", "name": "g", "points": [[0.5, 0.5, 0.05]], "direction": [1, 0, 0]})"),
                0.3, 1e-12);
}

TEST_F(VofFunctions, InterfaceHeightOnAWarpedMeshIsWithinAFractionOfACell) {
    // Interior points moved at random by up to 0.3 of the spacing (0.2 along
    // z): the lines' lengths through the cells are exact (a full column reads
    // the top), but a cut cell's alpha is its volume's share, not the line's.
    const Vec3 box(1, 1, 1);
    useMesh(test::warpedMesh(*test::boxMesh(box, 6, 7, 5), box, Vec3(1.0 / 6, 1.0 / 7, 1.0 / 5), 0.3, 5),
            R"({"sides": {"alpha": "zeroGradient"}})");
    store.setGravity({Vec3(0, 0, -9.81), 0});
    const std::string gauges = R"("points": [[0.31, 0.52, 0.5], [0.77, 0.18, 0.9]])";
    setAlpha(R"([{"type": "halfSpace", "point": [0, 0, 2], "normal": [0, 0, 1], "value": 1}])");
    make(R"({"type": "interfaceHeight", "name": "full", )" + gauges + "}")->execute(0.0, true);
    setAlpha(R"([{"type": "halfSpace", "point": [0, 0, 0.61], "normal": [0, 0, 1], "value": 1}])");
    make(R"({"type": "interfaceHeight", "name": "layer", )" + gauges + "}")->execute(0.0, true);
    for (int k = 1; k <= 2; ++k) {
        EXPECT_NEAR(rows("full")[0][k], 1.0, 1e-12);
        EXPECT_NEAR(rows("layer")[0][k], 0.61, 0.15 * 0.2);  // measured 0.014 and 0.023
    }
}

TEST_F(VofFunctions, InterfaceHeightNeedsAnUpDirectionAndTheMesh) {
    EXPECT_THAT(errorOf(R"({"type": "interfaceHeight", "name": "g", "points": [[0.5, 0.5, 0.05]]})"),
                HasSubstr("no gravity, so the gauges need \"direction\""));
    EXPECT_THAT(errorOf(R"({"type": "interfaceHeight", "name": "g", "points": [[1.5, 0.5, 0.05]], "direction": [0, 1, 0]})"),
                HasSubstr("the vertical line through point 0 (1.500000, 0.500000, 0.050000) misses the mesh"));
}

}  // namespace
}  // namespace numels
