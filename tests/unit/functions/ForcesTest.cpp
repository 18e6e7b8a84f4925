// The forces function object and the load sums under it (fvm/PatchLoads)
// on a 3-D box [0, 2] x [0, 1] x [0, 0.5] of 4 x 5 x 2 cells with manufactured
// fields whose loads are known in closed form:
//   p  = p0 + b x      (fixedValue at the x ends, zeroGradient elsewhere: exact face values)
//   U  = (a y, 0, 0)   (bottom wall at rest, top wall moving at a; a linear
//                       profile, so the one-sided wall gradient is exact)
//   mu = m0 + m1 x
// The face sums are exact for these integrands (linear, or bilinear on the
// rectangular faces), so the loads match to round-off.
#include "FieldTestSupport.hpp"
#include "FunctionTestSupport.hpp"

#include "InputError.hpp"
#include "algorithm/FunctionObject.hpp"
#include "fields/BoundaryBuilder.hpp"
#include "fvm/PatchLoads.hpp"
#include "mesh/PolyMesh.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <unistd.h>

namespace numels {
namespace {

using testing::HasSubstr;
namespace fs = std::filesystem;

constexpr double p0 = 1000, b = -30, a = 3, m0 = 1e-3, m1 = 5e-4;
const Vec3 centre(1.0, 0.2, 0.1);

std::unique_ptr<mesh::PolyMesh> box() {
    const Dict d = Dict::parse(R"({"type": "block",
        "blocks": [{"min": [0, 0, 0], "max": [2, 1, 0.5], "cells": [4, 5, 2],
        "patches": {"x-": "inlet", "x+": "outlet", "y-": "bottomWall", "y+": "topWall", "z-": "front", "z+": "back"}}],
        "patches": {"inlet": {"type": "patch"}, "outlet": {"type": "patch"}, "bottomWall": {"type": "wall"},
                    "topWall": {"type": "wall"}, "front": {"type": "patch"}, "back": {"type": "patch"}}})",
                               "case.json");
    return registry::Registry<mesh::MeshSource>::instance().create({"."}, d)->build();
}

void vectorNear(const Vec3& expected, double tolerance, const Vec3& found) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(found[k], expected[k], tolerance) << "component " << k;
}

struct ForceBox : testing::Test {
    std::unique_ptr<mesh::PolyMesh> mesh = box();
    fields::FieldStore store;
    fields::CellField<double> p{"p", *mesh, 0.0}, mu{"mu", *mesh, 0.0};
    fields::CellField<Vec3> U{"U", *mesh, Vec3::Zero()};
    fs::path dir = fs::temp_directory_path() / ("numels-forces-" + std::to_string(::getpid()));

    void SetUp() override {
        for (Index c = 0; c < mesh->nCells(); ++c) {
            const Vec3& x = mesh->geometry().C[c];
            p[c] = p0 + b * x.x();
            U[c] = Vec3(a * x.y(), 0, 0);
            mu[c] = m0 + m1 * x.x();
        }
        const std::string pEnds = R"("inlet": {"p": {"type": "fixedValue", "value": )" + std::to_string(p0) +
                                  R"(}}, "outlet": {"p": {"type": "fixedValue", "value": )" +
                                  std::to_string(p0 + 2 * b) + "}}";
        fields::buildBoundary(p, Dict::parse("{" + pEnds + R"(, "(bottom|top)Wall|front|back": {"p": "zeroGradient"}})",
                                             "case.json"),
                              store);
        fields::buildBoundary(U, Dict::parse(R"({"bottomWall": {"U": "noSlip"},
            "topWall": {"U": {"type": "fixedValue", "value": [)" + std::to_string(a) + R"(, 0, 0]}},
            "inlet|outlet|front|back": {"U": "zeroGradient"}})", "case.json"), store);
        fields::buildBoundary(mu, Dict::parse(R"({".*": {"mu": "zeroGradient"}})", "case.json"), store);
        for (auto* f : {&p, &mu}) f->correctBoundary();
        U.correctBoundary();
        store.addScalar("p", &p);
        store.addScalar("mu", &mu);
        store.addVector("U", &U);
    }
    void TearDown() override { fs::remove_all(dir); }

    fvm::PatchLoads loadsOn(const std::vector<std::string>& names, double pRef = 0) const {
        std::vector<Index> patches;
        for (const auto& n : names) patches.push_back(mesh->findPatch(n));
        return fvm::patchLoads(*mesh, patches, p, pRef, U, mu, centre);
    }
    std::unique_ptr<algorithm::FunctionObject> make(const std::string& json) {
        return test::makeFunction(*mesh, store, dir, json);
    }
    std::string errorOf(const std::string& json) { return test::functionError(*mesh, store, dir, json); }
    /// The header and the one row a forces object writes at t = 0.5.
    std::pair<std::string, std::vector<double>> rowOf(const std::string& json) {
        auto forces = make(json);
        forces->execute(0.5, false);
        forces.reset();
        std::ifstream in(dir / "history" / "f.csv");
        std::string header, line, cell;
        std::getline(in, header);
        std::getline(in, line);
        std::vector<double> row;
        std::istringstream cells(line);
        while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
        return {header, row};
    }
};

// Round-off of sums of p0 S_f over a hundred faces (1e-13 of p0 measured).
constexpr double pressureRoundOff = 1e-13 * p0;

TEST_F(ForceBox, PressureForceOnTheClosedBoxIsTheGradientTimesTheVolume) {
    // Gauss: the integral of p n over a closed surface is that of grad p over
    // the volume, and of (x - c) x p n that of (x - c) x grad p.
    const auto loads = loadsOn({"inlet", "outlet", "bottomWall", "topWall", "front", "back"});
    const double V = 2 * 1 * 0.5;
    const Vec3 centroid(1, 0.5, 0.25);
    vectorNear(Vec3(b * V, 0, 0), pressureRoundOff, loads.pressureForce);
    vectorNear(b * V * (centroid - centre).cross(Vec3::UnitX()), pressureRoundOff, loads.pressureMoment);
}

TEST_F(ForceBox, ReferencePressureIsSubtractedOnAnOpenPatch) {
    const double pRef = 400, A = 1 * 0.5;
    const auto loads = loadsOn({"outlet"}, pRef);
    const double pOut = p0 + 2 * b - pRef;
    // S_f points out of the box: the fluid pushes the outlet face in +x.
    vectorNear(Vec3(pOut * A, 0, 0), pressureRoundOff, loads.pressureForce);
    vectorNear(pOut * A * (Vec3(2, 0.5, 0.25) - centre).cross(Vec3::UnitX()), pressureRoundOff, loads.pressureMoment);
    vectorNear(Vec3::Zero(), 1e-15, loads.viscousForce);  // zeroGradient U: no slip against the face
}

TEST_F(ForceBox, WallShearIsMuTimesTheShearRateAlongTheFlow) {
    const double A = 2 * 0.5, muMean = m0 + m1 * 1.0, tau = muMean * a;
    const double tolerance = 1e-14 * tau * A;
    // The flow drags the wall at rest downstream (+x) and holds the moving wall back.
    const auto bottom = loadsOn({"bottomWall"});
    vectorNear(Vec3(tau * A, 0, 0), tolerance, bottom.viscousForce);
    vectorNear(tau * A * Vec3(0, 0.25 - centre.z(), centre.y()), tolerance, bottom.viscousMoment);
    const auto top = loadsOn({"topWall"});
    vectorNear(Vec3(-tau * A, 0, 0), tolerance, top.viscousForce);
    vectorNear(-tau * A * Vec3(0, 0.25 - centre.z(), -(1 - centre.y())), tolerance, top.viscousMoment);
    // The walls' pressure: p over the wall, pushing it out of the box.
    vectorNear(Vec3(0, -(p0 + b * 1.0) * A, 0), pressureRoundOff, bottom.pressureForce);
}

TEST_F(ForceBox, WallNormalVelocityDifferenceIsNoLoad) {
    // v = a y as well: only the tangential part of U_P - U_f is shear.
    for (Index c = 0; c < mesh->nCells(); ++c) U[c].y() = a * mesh->geometry().C[c].y();
    U.correctBoundary();
    const auto bottom = loadsOn({"bottomWall"});
    EXPECT_NEAR(bottom.viscousForce.x(), (m0 + m1) * a * 1.0, 1e-15);
    EXPECT_EQ(bottom.viscousForce.y(), 0.0);
}

TEST_F(ForceBox, HistoryHasForcesMomentsAndDirectionsInSIUnits) {
    const auto [header, row] = rowOf(R"({"type": "forces", "name": "f", "patches": ["bottomWall", "outlet"],
        "centreOfRotation": [1, 0.2, 0.1], "referencePressure": 400,
        "directions": {"drag": [2, 0, 0], "lift": [0, -1, 0]}})");
    EXPECT_EQ(header,
              "t [s],Fp_x [N],Fp_y [N],Fp_z [N],Fv_x [N],Fv_y [N],Fv_z [N],F_x [N],F_y [N],F_z [N],"
              "Mp_x [N m],Mp_y [N m],Mp_z [N m],Mv_x [N m],Mv_y [N m],Mv_z [N m],M_x [N m],M_y [N m],M_z [N m],"
              "drag [N],lift [N]");
    ASSERT_EQ(row.size(), 21u);
    const auto loads = loadsOn({"bottomWall", "outlet"}, 400);
    const Vec3 F = loads.pressureForce + loads.viscousForce, M = loads.pressureMoment + loads.viscousMoment;
    const std::vector<double> expected{0.5,
                                       loads.pressureForce.x(), loads.pressureForce.y(), loads.pressureForce.z(),
                                       loads.viscousForce.x(), loads.viscousForce.y(), loads.viscousForce.z(),
                                       F.x(), F.y(), F.z(),
                                       loads.pressureMoment.x(), loads.pressureMoment.y(), loads.pressureMoment.z(),
                                       loads.viscousMoment.x(), loads.viscousMoment.y(), loads.viscousMoment.z(),
                                       M.x(), M.y(), M.z(), F.x(), -F.y()};
    for (std::size_t i = 0; i < expected.size(); ++i)
        EXPECT_NEAR(row[i], expected[i], 1e-11 * std::max(1.0, std::abs(expected[i]))) << "column " << i;
    // Both patches' pressure and the bottom wall's shear, against the closed forms.
    EXPECT_NEAR(row[7], (p0 + 2 * b - 400) * 0.5 + (m0 + m1) * a * 1.0, 1e-9);
    EXPECT_NEAR(row[8], -(p0 + b - 400) * 1.0, 1e-9);
}

TEST_F(ForceBox, PatternsSelectEachPatchOnce) {
    const auto [header, byName] = rowOf(R"({"type": "forces", "name": "f", "patches": ["bottomWall", "topWall"],
        "centreOfRotation": [1, 0.2, 0.1]})");
    fs::remove_all(dir);
    const auto [header2, byPattern] = rowOf(R"({"type": "forces", "name": "f", "patches": [".*Wall", "bottom.*"],
        "centreOfRotation": [1, 0.2, 0.1]})");
    EXPECT_EQ(header2, header);
    EXPECT_EQ(byPattern, byName);
    // The walls' shear cancels (top and bottom), their moments about z add:
    // tau A (c_y + (1 - c_y)).
    EXPECT_NEAR(byName[4], 0.0, 1e-15);
    EXPECT_NEAR(byName[15], (m0 + m1) * a * 1.0, 1e-14);
}

TEST_F(ForceBox, BadPatchesAndFieldsAreNamed) {
    const std::string start = R"({"type": "forces", "name": "f", "centreOfRotation": [0, 0, 0], )";
    EXPECT_THAT(errorOf(start + R"("patches": ["bottomWal"]})"),
                HasSubstr("no patch \"bottomWal\" in the mesh; did you mean \"bottomWall\"?"));
    EXPECT_THAT(errorOf(start + R"("patches": [".*Hull"]})"), HasSubstr("the pattern \".*Hull\" matches no patch"));
    EXPECT_THAT(errorOf(start + R"("patches": ["(hull"]})"),
                HasSubstr("\"(hull\" is neither a patch nor a valid regular expression"));
    EXPECT_THAT(errorOf(start + R"("patches": ["inlet"], "pressureField": "P"})"),
                HasSubstr("no pressure field \"P\"; did you mean \"p\"?"));
    EXPECT_THAT(errorOf(start + R"("patches": ["inlet"], "directions": {"drag": [0, 0, 0]}})"),
                HasSubstr("expected a non-zero direction"));
    EXPECT_THAT(errorOf(start + R"("patches": ["inlet"], "directions": {"drag,x": [1, 0, 0]}})"),
                HasSubstr("heads a column"));
    EXPECT_THAT(errorOf(R"({"type": "forces", "name": "f", "patches": ["inlet"]})"),
                HasSubstr("missing required key \"centreOfRotation\""));
}

TEST(Forces, MissingViscosityIsNamedWithTheFieldsThereAre) {
    const auto mesh = box();
    fields::FieldStore store;
    fields::CellField<double> p{"p", *mesh, 0.0};
    fields::CellField<Vec3> U{"U", *mesh, Vec3::Zero()};
    store.addScalar("p", &p);
    store.addVector("U", &U);
    const Dict d = Dict::parse(
        R"({"type": "forces", "name": "f", "patches": ["inlet"], "centreOfRotation": [0, 0, 0]})", "case.json");
    try {
        registry::Registry<algorithm::FunctionObject>::instance().create({*mesh, store, ".", std::nullopt}, d);
        ADD_FAILURE() << "no error without mu";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("this run has no dynamic viscosity field \"mu\""));
        EXPECT_THAT(e.what(), HasSubstr("fields of this run: U, p"));
    }
}

TEST(Forces, AnEmptyPatchCarriesNoLoad) {
    const auto mesh = test::unitSquare(4);
    fields::FieldStore store;
    const Dict d = Dict::parse(
        R"({"type": "forces", "name": "f", "patches": ["frontAndBack"], "centreOfRotation": [0, 0, 0]})", "case.json");
    try {
        registry::Registry<algorithm::FunctionObject>::instance().create({*mesh, store, ".", std::nullopt}, d);
        ADD_FAILURE() << "no error for an empty patch";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("patch \"frontAndBack\" is empty"));
    }
}

}  // namespace
}  // namespace numels
