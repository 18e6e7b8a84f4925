// The `hull` mesh source and the hull hydrostatics: the Wigley hull's grid
// against the exact hull (tests/verification/data/wigley_hull_geometry.csv),
// its quality at the CI and the reference paper's resolutions, its input
// errors; hydrostatics against the exact figures of a heeled box and the
// Wigley hull's closed forms.
#include "MeshTestSupport.hpp"

#include "StructuredBlock.hpp"
#include "mesh/FloatingEquilibrium.hpp"
#include "mesh/Hydrostatics.hpp"
#include "mesh/MeshQuality.hpp"

#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>

namespace numels::mesh::test {
namespace {

constexpr double wigleyLength = 4.0, wigleyBeam = 0.4, wigleyDraft = 0.25;

std::string wigleyMesh(double refinement, const std::string& extraKeys = "") {
    std::ostringstream json;
    json << R"({"type": "hull", "hull": {"form": {"type": "wigley", "length": 4, "beam": 0.4, "draft": 0.25}},
      "domain": {"ahead": 0.5, "behind": 1.0, "side": 0.75, "depth": 0.75, "air": 0.1},
      "bandHeight": 0.06, "bandCells": 10, "firstCellHeight": 0.002, "refinement": )"
         << refinement << extraKeys << "}";
    return json.str();
}

// The patches of the hull: "hull", or its parts "hullBottom", "hullSide", "hullTransom".
std::vector<Index> hullPatches(const PolyMesh& mesh) {
    std::vector<Index> patches;
    for (Index p = 0; p < static_cast<Index>(mesh.patches().size()); ++p)
        if (mesh.patches()[p].name.rfind("hull", 0) == 0) patches.push_back(p);
    return patches;
}

HullHydrostatics uprightHydrostatics(const PolyMesh& mesh, const std::string& patch) {
    if (patch == "hull") return hullHydrostatics(mesh, hullPatches(mesh), WaterPlane{}, true);
    return hullHydrostatics(mesh, {mesh.findPatch(patch)}, WaterPlane{}, true);
}

// The Wigley hull's wetted area (both sides) at its design draft,
// int sqrt(1 + y_x^2 + y_z^2) dx dz, by the midpoint rule on a fine grid.
double exactWigleyWettedArea() {
    constexpr int n = 2000;
    const double L = wigleyLength, B = wigleyBeam, T = wigleyDraft;
    const double dx = L / n, dz = T / n;
    double area = 0;
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k) {
            const double xi = 2 * (-0.5 * L + (i + 0.5) * dx) / L, zeta = -1 + (k + 0.5) * dz / T;
            const double yx = 0.5 * B * (-4 * xi / L) * (1 - zeta * zeta);
            const double yz = 0.5 * B * (1 - xi * xi) * (-2 * zeta / T);
            area += std::sqrt(1 + yx * yx + yz * yz) * dx * dz;
        }
    return 2 * area;
}

TEST(HullMesh, WigleyGridConvergesToTheExactVolumeAndWettedArea) {
    const double exactVolume = 4.0 / 9.0 * wigleyLength * wigleyBeam * wigleyDraft;
    const double exactArea = exactWigleyWettedArea();
    double lastVolumeError = 1, lastAreaError = 1;
    for (double refinement : {0.35, 0.7, 1.4}) {
        const auto mesh = meshFromJson(wigleyMesh(refinement));
        const auto h = uprightHydrostatics(*mesh, "hull");
        const double volumeError = std::abs(h.volume / exactVolume - 1);
        const double areaError = std::abs(h.wettedArea / exactArea - 1);
        std::cout << "refinement " << refinement << ": " << mesh->nCells() << " cells, volume error " << volumeError
                  << ", wetted area error " << areaError << "\n";
        // Faceted from inside a convex hull: the error falls by about 4 when the spacing halves.
        EXPECT_LT(volumeError, 0.6 * lastVolumeError) << "refinement " << refinement;
        EXPECT_LT(areaError, 0.6 * lastAreaError) << "refinement " << refinement;
        lastVolumeError = volumeError;
        lastAreaError = areaError;
    }
    EXPECT_LT(lastVolumeError, 2e-3);
    EXPECT_LT(lastAreaError, 2e-3);
}

TEST(HullMesh, WigleyHydrostaticsMatchTheClosedFormsWithinHalfAPercent) {
    const auto mesh = meshFromJson(wigleyMesh(1.0));  // the reference paper's ~95 000 cells
    const auto h = uprightHydrostatics(*mesh, "hull");
    const double L = wigleyLength, B = wigleyBeam, T = wigleyDraft;
    EXPECT_NEAR(h.volume / (L * B * T), 4.0 / 9.0, 0.005 * 4.0 / 9.0);
    EXPECT_NEAR(h.keelToBuoyancy / T, 5.0 / 8.0, 0.005 * 5.0 / 8.0);
    EXPECT_NEAR(h.transverseMetacentricRadius, 3 * B * B / (35 * T), 0.005 * 3 * B * B / (35 * T));
    EXPECT_NEAR(h.waterplaneArea / (L * B), 2.0 / 3.0, 0.005 * 2.0 / 3.0);
    EXPECT_NEAR(h.keelDepth, T, 1e-12);
    EXPECT_NEAR(h.centreOfBuoyancy.x(), 0.0, 1e-6 * L);  // fore-and-aft symmetric
    EXPECT_NEAR(h.centreOfBuoyancy.y(), 0.0, 1e-12);     // mirrored
}

TEST(HullMesh, QualityWithinLimitsAtTheCiAndPaperResolutions) {
    for (double refinement : {0.35, 1.0}) {
        const auto mesh = meshFromJson(wigleyMesh(refinement));
        const auto q = checkQuality(*mesh);
        EXPECT_TRUE(q.errors.empty()) << "refinement " << refinement << ": " << q.errors.front();
        EXPECT_LT(q.maxNonOrthogonality, 50.0) << "refinement " << refinement;
        EXPECT_LT(q.maxSkewness, 2.0) << "refinement " << refinement;
        EXPECT_EQ(q.nNonPositiveNormalDistance, 0);
    }
    EXPECT_NEAR(meshFromJson(wigleyMesh(0.35))->nCells(), 20000, 5000);
    EXPECT_NEAR(meshFromJson(wigleyMesh(1.0))->nCells(), 95000, 5000);
}

TEST(HullMesh, DomainIsTheBoxLessTheHull) {
    const auto mesh = meshFromJson(wigleyMesh(0.35));
    double total = 0;
    for (double v : mesh->geometry().V) total += v;
    // Half the hull is inside the half domain: below the waterline its
    // (faceted) volume, above it the waterplane carried up to the top.
    const auto h = uprightHydrostatics(*mesh, "hull");
    const double air = 0.1 * wigleyLength, box = 10.0 * 3.0 * (3.0 + air);
    EXPECT_NEAR(total, box - 0.5 * h.volume - 0.5 * h.waterplaneArea * air, 1e-9 * box);
    // Patches and their types, the hull first.
    EXPECT_EQ(mesh->patchNames(), (std::vector<std::string>{"hull", "inlet", "outlet", "side", "bottom", "top",
                                                            "symmetry"}));
    EXPECT_EQ(mesh->patches()[0].type, PatchType::wall);
    EXPECT_EQ(mesh->patches()[6].type, PatchType::symmetry);
}

TEST(HullMesh, RefinementScalesTheCellCountsButNotTheFirstCell) {
    const auto coarse = meshFromJson(wigleyMesh(0.5)), fine = meshFromJson(wigleyMesh(1.0));
    // Amidships at the waterline the first cell is 2 mm from the hull either way.
    auto firstCellDistance = [](const PolyMesh& mesh) {
        const Patch& hull = mesh.patches()[mesh.findPatch("hull")];
        double best = 1e9, distance = 0;
        for (Index f = hull.start; f < hull.start + hull.size; ++f) {
            const Vec3& c = mesh.geometry().Cf[f];
            const double score = std::abs(c.x()) + std::abs(c.z());
            if (score < best) {
                best = score;
                distance = std::abs((mesh.geometry().C[mesh.owner()[f]] - c).dot(mesh.geometry().Sf[f].normalized()));
            }
        }
        return distance;
    };
    EXPECT_NEAR(firstCellDistance(*coarse), 0.001, 2e-4);  // half the first cell height
    EXPECT_NEAR(firstCellDistance(*fine), 0.001, 2e-4);
    EXPECT_GT(fine->nCells(), 2 * coarse->nCells());
}

TEST(HullMesh, RefusesAHullThatDoesNotFitTheDomain) {
    const auto side = inputErrorOf([] {
        meshFromJson(R"({"type": "hull", "hull": {"form": {"type": "wigley", "length": 4, "beam": 0.4, "draft": 0.25}},
                         "domain": {"side": 0.2}})");
    });
    EXPECT_NE(side.find("the hull does not fit"), std::string::npos) << side;
    const auto depth = inputErrorOf([] {
        meshFromJson(R"({"type": "hull", "hull": {"form": {"type": "wigley", "length": 4, "beam": 0.4, "draft": 0.25}},
                         "domain": {"depth": 0.05}})");
    });
    EXPECT_NE(depth.find("no room under the keel"), std::string::npos) << depth;
}

TEST(HullMesh, RefusesAFirstCellLargerThanTheBandItSitsIn) {
    const auto message = inputErrorOf([] { meshFromJson(wigleyMesh(1.0, R"(, "firstCellHeight": 0.02)")); });
    EXPECT_NE(message.find("larger than the band's cells"), std::string::npos) << message;
}

TEST(HullMesh, RefusesABandReachingTheKeel) {
    const auto message = inputErrorOf([] { meshFromJson(wigleyMesh(1.0, R"(, "bandHeight": 0.3)")); });
    EXPECT_NE(message.find("reaches the keel"), std::string::npos) << message;
}

std::string bargeMesh(double refinement, double bilgeRadius, const std::string& extraKeys = "") {
    std::ostringstream json;
    json << R"({"type": "hull", "hull": {"form": {"type": "barge", "length": 4, "beam": 1, "draft": 0.2, "depth": 0.5,
                                                  "bilgeRadius": )"
         << bilgeRadius << R"(}},
      "domain": {"ahead": 0.5, "behind": 1.0, "side": 0.75, "depth": 0.75, "air": 0.06},
      "bandHeight": 0.06, "bandCells": 10, "firstCellHeight": 0.002, "refinement": )"
         << refinement << extraKeys << "}";
    return json.str();
}

TEST(HullMesh, SharpBargeGridHasTheBoxsExactHydrostatics) {
    // Flat faces only: the grid, the blocks behind and ahead of its transoms
    // and the hydrostatics are exact to round-off.
    const double L = 4, B = 1, T = 0.2;
    const auto mesh = meshFromJson(bargeMesh(0.5, 0.0));
    const auto h = uprightHydrostatics(*mesh, "hull");
    EXPECT_NEAR(h.volume, L * B * T, 1e-12);
    EXPECT_NEAR(h.keelToBuoyancy, T / 2, 1e-12);
    EXPECT_NEAR(h.waterplaneArea, L * B, 1e-12);
    EXPECT_NEAR(h.transverseMetacentricRadius, B * B / (12 * T), 1e-12);
    EXPECT_NEAR(h.longitudinalMetacentricRadius, L * L / (12 * T), 1e-10);
    EXPECT_NEAR(h.wettedArea, L * (B + 2 * T) + 2 * B * T, 1e-12);  // bottom, sides, the two transoms
    double total = 0;
    for (double v : mesh->geometry().V) total += v;
    const double top = 0.06 * L, box = 10.0 * 3.0 * (3.0 + top);
    EXPECT_NEAR(total, box - 0.5 * L * B * (T + top), 1e-9 * box);
    EXPECT_TRUE(checkQuality(*mesh).errors.empty());
    // Its parts: the bottom (below the bilge's middle), the sides, the transoms.
    EXPECT_EQ(mesh->patchNames(), (std::vector<std::string>{"hullBottom", "hullSide", "hullTransom", "inlet", "outlet",
                                                            "side", "bottom", "top", "symmetry"}));
    auto area = [&](const std::string& name) {
        const Patch& p = mesh->patches()[mesh->findPatch(name)];
        double a = 0;
        for (Index f = p.start; f < p.start + p.size; ++f) a += mesh->geometry().magSf[f];
        return a;
    };
    const double air = 0.06 * L;
    EXPECT_NEAR(area("hullBottom"), 0.5 * L * B, 1e-12);
    EXPECT_NEAR(area("hullSide"), L * (T + air), 1e-12);
    EXPECT_NEAR(area("hullTransom"), 2 * 0.5 * B * (T + air), 1e-12);
}

TEST(HullMesh, RoundBilgeBargeIsWithinItsBilgeChordsOfTheExactVolume) {
    // The bilge's quarter circle is two chords at every refinement (HullMesh.cpp
    // says why): the volume falls short by the two circular segments a side,
    // R^2 (theta - sin theta) / 2 each with theta = pi/4, to round-off.
    const double L = 4, B = 1, T = 0.2, R = 0.05;
    const double theta = std::numbers::pi / 4;
    const double exact = L * (B * T - (4 - std::numbers::pi) * R * R / 2);
    const double chords = L * 2 * 2 * R * R * (theta - std::sin(theta)) / 2;
    for (double refinement : {0.35, 1.0}) {
        const auto mesh = meshFromJson(bargeMesh(refinement, R));
        EXPECT_NEAR(uprightHydrostatics(*mesh, "hull").volume, exact - chords, 1e-12) << "refinement " << refinement;
        const auto q = checkQuality(*mesh);
        EXPECT_TRUE(q.errors.empty());
        EXPECT_LT(q.maxNonOrthogonality, 50.0) << "refinement " << refinement;
    }
}

TEST(HullMesh, RefusesADomainTopAboveTheDeck) {
    const auto message = inputErrorOf([] { meshFromJson(bargeMesh(1.0, 0.05, R"(, "domain": {"air": 0.1})")); });
    EXPECT_NE(message.find("above the deck"), std::string::npos) << message;
}

TEST(HullMesh, RefusesABandBelowTheBargesSide) {
    const auto message = inputErrorOf([] { meshFromJson(bargeMesh(1.0, 0.05, R"(, "bandHeight": 0.18)")); });
    EXPECT_NE(message.find("below the hull's side"), std::string::npos) << message;
}

TEST(HullMesh, RefusesADraftAboveTheDeck) {
    const auto message = inputErrorOf([] {
        meshFromJson(R"({"type": "hull", "hull": {"form": {"type": "barge", "length": 4, "beam": 1, "draft": 0.6,
                                                            "depth": 0.5}}})");
    });
    EXPECT_NE(message.find("is not below the deck"), std::string::npos) << message;
}

// A box hull, 1 m long, 0.4 m wide, through the top of a half domain and
// 0.1 m below the waterline: the blocks around it, the box's block left out.
std::string boxHullMesh() {
    const double x[] = {-2, -0.5, 0.5, 2}, y[] = {0, 0.2, 2}, z[] = {-2, -0.1, 1};
    const int hole[] = {1, 0, 1};
    std::ostringstream json;
    json << R"({"type": "block", "patches": {"hull": {"type": "wall"}, "outer": {"type": "patch"},
                "symmetry": {"type": "symmetry"}}, "blocks": [)";
    bool first = true;
    for (int c = 0; c < 2; ++c)
        for (int b = 0; b < 2; ++b)
            for (int a = 0; a < 3; ++a) {
                const int at[] = {a, b, c}, n[] = {3, 2, 2};
                if (a == hole[0] && b == hole[1] && c == hole[2]) continue;
                json << (first ? "" : ",") << R"({"min": [)" << x[a] << "," << y[b] << "," << z[c] << R"(], "max": [)"
                     << x[a + 1] << "," << y[b + 1] << "," << z[c + 1] << R"(], "cells": [2, 2, 2], "patches": {)";
                first = false;
                bool firstSide = true;
                for (int side = 0; side < 6; ++side) {
                    int next[] = {at[0], at[1], at[2]};
                    next[side / 2] += side % 2 ? 1 : -1;
                    std::string patch;
                    if (next[side / 2] < 0 || next[side / 2] >= n[side / 2])
                        patch = side == 2 ? "symmetry" : "outer";
                    else if (next[0] == hole[0] && next[1] == hole[1] && next[2] == hole[2])
                        patch = "hull";
                    if (patch.empty()) continue;
                    json << (firstSide ? "" : ",") << "\"" << StructuredBlock::sideNames()[side] << "\": \"" << patch << "\"";
                    firstSide = false;
                }
                json << "}}";
            }
    json << "]}";
    return json.str();
}

TEST(Hydrostatics, HeeledBoxMatchesTheExactFigures) {
    const auto mesh = meshFromJson(boxHullMesh());
    const double L = 1.0, B = 0.4, T = 0.1;
    const auto upright = uprightHydrostatics(*mesh, "hull");
    EXPECT_NEAR(upright.volume, L * B * T, 1e-14);
    EXPECT_NEAR(upright.keelToBuoyancy, T / 2, 1e-14);
    EXPECT_NEAR(upright.transverseMetacentricRadius, B * B / (12 * T), 1e-13);
    EXPECT_NEAR(upright.longitudinalMetacentricRadius, L * L / (12 * T), 1e-13);
    EXPECT_NEAR(upright.wettedArea, L * B + 2 * (L + B) * T, 1e-13);
    // Heeled: the plane z = t y. A wall-sided box keeps its volume; its
    // centre of buoyancy moves to y = t B^2 / (12 T), z = t^2 B^2 / (24 T) - T/2.
    const double t = 0.2;
    const auto heeled = hullHydrostatics(*mesh, {mesh->findPatch("hull")}, {Vec3::Zero(), Vec3(0, -t, 1).normalized()},
                                         true);
    EXPECT_NEAR(heeled.volume, L * B * T, 1e-14);
    EXPECT_NEAR(heeled.centreOfBuoyancy.y(), t * B * B / (12 * T), 1e-13);
    EXPECT_NEAR(heeled.centreOfBuoyancy.z(), t * t * B * B / (24 * T) - T / 2, 1e-13);
    const double width = B * std::sqrt(1 + t * t);
    EXPECT_NEAR(heeled.waterplaneArea, L * width, 1e-13);
    EXPECT_NEAR(heeled.transverseMetacentricRadius, L * width * width * width / 12 / (L * B * T), 1e-12);
    // Without the mirror the half box is seen.
    EXPECT_NEAR(hullHydrostatics(*mesh, {mesh->findPatch("hull")}, WaterPlane{}, false).volume, 0.5 * L * B * T, 1e-14);
}

TEST(FloatingEquilibrium, BoxFloatsAtItsDraftAndTrimsAsTheWallSidedFormulaSays) {
    const auto mesh = meshFromJson(boxHullMesh());
    const double L = 1, B = 0.4, rho = 1000, draft = 0.08;
    const Index hull = mesh->findPatch("hull");
    const double mass = rho * L * B * draft;  // floats 2 cm deeper in the mesh than its waterline z = 0
    const auto level = floatingEquilibrium(*mesh, {hull}, true, mass, Vec3(0, 0, -0.05), rho);
    EXPECT_NEAR(level.sinkage, -0.1 + draft, 1e-9);
    EXPECT_NEAR(level.trimDegrees, 0, 1e-7);
    EXPECT_NEAR(level.heelDegrees, 0, 1e-12);
    // G 5 cm forward: the bow goes down until B is on the normal through G.
    // A box is wall-sided: tan(t) (GM + BM tan^2(t) / 2) = xG exactly while
    // no end leaves the water or meets the deck.
    const Vec3 G(0.05, 0, -0.05);
    const auto trimmed = floatingEquilibrium(*mesh, {hull}, true, mass, G, rho);
    EXPECT_NEAR(rho * trimmed.hydrostatics.volume, mass, 1e-8 * mass);
    EXPECT_LT((trimmed.hydrostatics.centreOfBuoyancy - G).cross(trimmed.plane.up).norm(), 1e-8);
    const double BM = L * L / (12 * draft), GM = draft / 2 + BM - (0.1 - 0.05);
    double t = G.x() / GM;
    for (int i = 0; i < 50; ++i) t = G.x() / (GM + 0.5 * BM * t * t);
    EXPECT_NEAR(trimmed.trimDegrees, std::atan(t) * 180 / std::numbers::pi, 1e-6);
    // The whole hull as meshed cannot carry ten tonnes.
    const auto sinks = inputErrorOf([&] { floatingEquilibrium(*mesh, {hull}, true, 1e4, G, rho); });
    EXPECT_NE(sinks.find("does not float"), std::string::npos) << sinks;
    const auto offCentre = inputErrorOf([&] { floatingEquilibrium(*mesh, {hull}, true, mass, Vec3(0, 0.01, 0), rho); });
    EXPECT_NE(offCentre.find("off the centre plane"), std::string::npos) << offCentre;
}

TEST(HullMesh, FullDomainIsTheHalfAndItsMirrorImage) {
    const auto half = meshFromJson(bargeMesh(0.35, 0.05));
    const auto full = meshFromJson(bargeMesh(0.35, 0.05, R"(, "halfDomain": false)"));
    EXPECT_EQ(full->nCells(), 2 * half->nCells());
    EXPECT_EQ(full->findPatch("symmetry"), -1);
    double halfVolume = 0, fullVolume = 0;
    for (double v : half->geometry().V) halfVolume += v;
    for (double v : full->geometry().V) fullVolume += v;
    EXPECT_NEAR(fullVolume, 2 * halfVolume, 1e-9 * fullVolume);
    // The whole hull, not mirrored, displaces what the mirrored half does.
    EXPECT_NEAR(hullHydrostatics(*full, hullPatches(*full), WaterPlane{}, false).volume,
                uprightHydrostatics(*half, "hull").volume, 1e-12);
    const auto q = checkQuality(*full);
    EXPECT_TRUE(q.errors.empty());
    EXPECT_NEAR(q.maxNonOrthogonality, checkQuality(*half).maxNonOrthogonality, 1e-9);
    // And a full Wigley grid heels: its centre of buoyancy moves to the low side.
    const auto wigley = meshFromJson(wigleyMesh(0.35, R"(, "halfDomain": false)"));
    const auto heeled = hullHydrostatics(*wigley, {wigley->findPatch("hull")},
                                         {Vec3::Zero(), Vec3(0, 0.1, 1).normalized()}, false);
    EXPECT_LT(heeled.centreOfBuoyancy.y(), -1e-3);
}

}  // namespace
}  // namespace numels::mesh::test
