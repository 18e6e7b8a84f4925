// The function objects (plugins/functions) on a distributed run's local
// meshes, run by mpirun on 1, 2 and 4 ranks: every one of them writes on
// rank 0 the files a serial run writes on the whole mesh (the same files,
// columns and rows, the numbers to the round-off of sums taken in another
// order), for a walled box and a periodic one, each cut by metis and in
// slabs. Fields are analytic (alpha a smooth step in z, U linear, p
// hydrostatic) and change between steps; a ghost holds its owner's value,
// as after a halo exchange. A rank that gave only its own part of a sum, or
// a point it does not hold, would differ from the serial files. The other
// ranks write nothing, and an input error is raised on every rank alike.
#include "FunctionTestSupport.hpp"
#include "PartitionTestSupport.hpp"

#include "InputError.hpp"
#include "OwnedPointCells.hpp"
#include "fields/BoundaryBuilder.hpp"
#include "fields/CellField.hpp"
#include "fields/CellLocator.hpp"
#include "fields/FieldStore.hpp"
#include "linear/LinearSolver.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/LocalMesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace numels::parallel {
namespace {

namespace fs = std::filesystem;

// ---- the fields of time t at a point ----
double alphaAt(const Vec3& x, double t) {
    return 0.5 * (1.0 - std::tanh((x.z() - 0.31 - 0.12 * x.x() + 0.05 * x.y() - 0.04 * t) / 0.07));
}
Vec3 velocityAt(const Vec3& x, double t) {
    return Vec3(1.0 + 2.0 * x.x() - x.y() + 0.5 * x.z() + t, -x.x() + 3.0 * x.y() + x.z() - 0.2 * t,
                0.3 * x.x() - 0.2 * x.y() - 1.5 * x.z());
}
double pressureAt(const Vec3& x, double t) {
    return 1000.0 * 9.81 * (0.8 - x.z()) + 50.0 * x.x() - 20.0 * x.y() + 100.0 * t;
}
double viscosityAt(const Vec3& x, double t) { return 1e-3 + 5e-4 * alphaAt(x, t) + 1e-4 * x.y(); }

/// The walled box: [0, 1] x [0, 0.6] x [0, 0.8], 8 x 5 x 6 graded cells.
std::unique_ptr<mesh::PolyMesh> wallBox() {
    return test::meshFromJson(R"({"type": "block", "blocks": [{"min": [0, 0, 0], "max": [1, 0.6, 0.8],
        "cells": [8, 5, 6], "grading": [1.5, 1, 0.7], "patches": {"x-": "inlet", "x+": "outlet", "y-": "walls",
        "y+": "walls", "z-": "bottom", "z+": "top"}}], "patches": {"inlet": {"type": "patch"},
        "outlet": {"type": "patch"}, "walls": {"type": "wall"}, "bottom": {"type": "wall"},
        "top": {"type": "patch"}}})");
}

/// Every field a function object may ask for, on one mesh.
struct Fields {
    const mesh::PolyMesh& mesh;
    fields::FieldStore store;
    fields::CellField<double> alpha, p, mu;
    fields::CellField<Vec3> U;
    std::vector<double> phi;
    linear::SolveStats pSolve, USolve;

    explicit Fields(const mesh::PolyMesh& m)
        : mesh(m), alpha("alpha", m, 0.0), p("p", m, 0.0), mu("mu", m, 0.0), U("U", m, Vec3::Zero()) {
        const Dict boundary = Dict::parse(R"({
            ".*": {"alpha": "zeroGradient", "p": "zeroGradient", "mu": "zeroGradient", "U": "zeroGradient"},
            "inlet": {"U": {"type": "fixedValue", "value": [1, 0.2, 0]}},
            "walls": {"U": {"type": "fixedValue", "value": [0, 0, 0]}, "alpha": {"type": "fixedValue", "value": 0.25}},
            "outlet": {"p": {"type": "fixedValue", "value": 2000}}})",
                                          "case.json");
        fields::buildBoundary(alpha, boundary, store);
        fields::buildBoundary(p, boundary, store);
        fields::buildBoundary(mu, boundary, store);
        fields::buildBoundary(U, boundary, store);
        store.addScalar("alpha", &alpha);
        store.addScalar("p", &p);
        store.addScalar("mu", &mu);
        store.addVector("U", &U);
        store.addFaceScalar("phi", &phi);
        store.addSolveStats("p", &pSolve);
        store.addSolveStats("U", &USolve);
        store.setGravity({Vec3(0, 0, -9.81), 0.4});
    }

    /// The fields of time t: cell c takes the value at `centre[c]` (the whole
    /// mesh's centre of its global cell, so that ghosts hold their owner's value).
    void set(double t, const std::vector<Vec3>& centre) {
        for (Index c = 0; c < mesh.nCells(); ++c) {
            alpha[c] = alphaAt(centre[c], t);
            p[c] = pressureAt(centre[c], t);
            mu[c] = viscosityAt(centre[c], t);
            U[c] = velocityAt(centre[c], t);
        }
        for (auto* f : {&alpha, &p, &mu}) f->correctBoundary();
        U.correctBoundary();
        const auto& g = mesh.geometry();
        phi.resize(static_cast<std::size_t>(mesh.nFaces()));
        for (Index f = 0; f < mesh.nFaces(); ++f) phi[f] = velocityAt(g.Cf[f], t).dot(g.Sf[f]);
        pSolve = {static_cast<int>(3 + 4 * t), 0.5 / (1 + t), 1e-9 * (1 + t), true};
        USolve = {2, 0.125 + t, 3e-8, true};
    }
};

std::vector<Vec3> centres(const mesh::PolyMesh& whole, const mesh::PolyMesh& mesh) {
    std::vector<Vec3> out;
    for (Index c = 0; c < mesh.nCells(); ++c)
        out.push_back(whole.geometry().C[mesh.partition() ? mesh.partition()->globalCell[c] : c]);
    return out;
}

// ---- the files: every number within 1e-12 of its column's scale, and the last printed digit ----
// A column's scale is its largest value, or a millionth of the file's if
// that is larger: a sum that cancels (a pressure force across a box, 4e-16
// for terms of 1e3) keeps the round-off of its terms, not of its value.
std::vector<std::vector<std::string>> cellsOf(const fs::path& file, std::string& header) {
    std::ifstream in(file);
    std::getline(in, header);
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> row;
        std::stringstream cells(line);
        for (std::string cell; std::getline(cells, cell, ',');) row.push_back(cell);
        rows.push_back(row);
    }
    return rows;
}

// One unit of the last digit printed in `text` (12 significant digits for
// histories, 10 for samples): two values a round-off apart may print so far apart.
double printedUnit(const std::string& text, int digits) {
    const double v = std::abs(std::stod(text));
    return v > 0 ? std::pow(10.0, std::floor(std::log10(v)) - digits + 1) : 0.0;
}

void expectSameFile(const fs::path& serial, const fs::path& distributed, int digits) {
    SCOPED_TRACE(serial.filename().string());
    ASSERT_TRUE(fs::exists(distributed)) << distributed;
    std::string h0, h1;
    const auto a = cellsOf(serial, h0), b = cellsOf(distributed, h1);
    EXPECT_EQ(h0, h1);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_FALSE(a.empty());
    std::vector<double> scale(a[0].size(), 0.0);
    for (const auto& row : a)
        for (std::size_t k = 0; k < row.size() && k < scale.size(); ++k)
            scale[k] = std::max(scale[k], std::abs(std::stod(row[k])));
    const double fileScale = *std::max_element(scale.begin(), scale.end());
    for (double& s : scale) s = std::max(s, 1e-6 * fileScale);
    for (std::size_t r = 0; r < a.size(); ++r) {
        ASSERT_EQ(a[r].size(), b[r].size()) << "row " << r;
        ASSERT_EQ(a[r].size(), scale.size()) << "row " << r;
        for (std::size_t k = 0; k < a[r].size(); ++k) {
            const double x = std::stod(a[r][k]), y = std::stod(b[r][k]);
            if (std::isnan(x)) {
                EXPECT_TRUE(std::isnan(y)) << "row " << r << " column " << k;
                continue;
            }
            const double tolerance =
                1e-12 * scale[k] + std::max(printedUnit(a[r][k], digits), printedUnit(b[r][k], digits));
            EXPECT_NEAR(x, y, tolerance) << "row " << r << " column " << k << " (" << h0 << ")";
        }
    }
}

/// The files under `root`, relative to it, sorted.
std::vector<fs::path> filesUnder(const fs::path& root) {
    std::vector<fs::path> files;
    if (!fs::exists(root)) return files;
    for (const auto& entry : fs::recursive_directory_iterator(root))
        if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), root));
    std::sort(files.begin(), files.end());
    return files;
}

/// A temporary folder of one test, `name` in a folder named by rank 0's process.
fs::path scratch(const std::string& name) {
    std::int64_t pid = ::getpid();
    world().broadcast(std::as_writable_bytes(std::span(&pid, 1)), 0);
    return fs::temp_directory_path() / ("numels-functions-mpi-" + std::to_string(pid)) / name;
}

/// Rank 0 removes a test's folder, and the process's folder once it is empty.
void removeScratch(const fs::path& root) {
    world().barrier();
    if (!world().master()) return;
    fs::remove_all(root);
    std::error_code ignored;
    fs::remove(root.parent_path(), ignored);
}

// ---- the function objects of the comparison, for a mesh with the walled box's patches or the periodic one's ----
std::vector<std::string> functionsFor(bool walled) {
    const std::string patches = walled ? R"(["inlet", "outlet", "walls", "top"])" : R"(["inlet", "outlet", "walls"])";
    const std::string loaded = walled ? R"(["walls", "bottom"])" : R"(["walls"])";
    const std::string top = walled ? "0.78" : "0.38";
    return {
        R"({"type": "probes", "name": "limited", "fields": ["alpha", "U", "p"],
            "points": [[0.11, 0.07, 0.05], [0.52, 0.33, 0.27], [0.93, 0.55, 0.35], [0.37, 0.21, 0.13],
                       [0.68, 0.47, 0.31], [0.21, 0.58, 0.02], [0.81, 0.13, 0.19]]})",
        R"({"type": "probes", "name": "cell", "fields": ["alpha", "mu"], "interpolation": "cell",
            "points": [[0.13, 0.09, 0.06], [0.87, 0.51, 0.33], [0.44, 0.29, 0.17]]})",
        R"({"type": "probes", "name": "linear", "fields": ["U"], "interpolation": "linear",
            "points": [[0.29, 0.41, 0.11], [0.74, 0.18, 0.22]]})",
        R"({"type": "lineSample", "name": "diagonal", "fields": ["alpha", "U", "p"], "start": [0, 0.05, 0],
            "end": [1, 0.55, )" + top + R"(], "nPoints": 23})",
        R"({"type": "phaseVolume", "name": "water"})",
        R"({"type": "residuals", "name": "residuals"})",
        R"({"type": "interfaceHeight", "name": "gauges", "points": [[0.23, 0.17, 0.1], [0.71, 0.43, 0.2],
            [0.5, 0.3, 0.3]]})",
        R"({"type": "interfaceHeight", "name": "slanted", "direction": [0.1, 0.05, 1], "points": [[0.4, 0.2, 0.1]]})",
        R"({"type": "interfaceFront", "name": "front", "direction": [0.2, 0.1, 1]})",
        R"({"type": "interfaceFront", "name": "band", "direction": [1, 0, 0.1], "threshold": 0.3,
            "bandPoint": [0, 0.3, 0], "bandNormal": [0, 1, 0], "bandHalfWidth": 0.07})",
        R"({"type": "surfaceFieldValue", "name": "patches", "patches": )" + patches + R"(,
            "fields": ["p", "U", "alpha"]})",
        R"({"type": "forces", "name": "hull", "patches": )" + loaded + R"(, "centreOfRotation": [0.3, 0.2, 0.1],
            "referencePressure": 10000, "viscosityField": "mu",
            "directions": {"drag": [1, 0, 0], "lift": [0, 0.2, 1]}})",
        R"({"type": "forces", "name": "everything", "patches": [".*"], "centreOfRotation": [0.7, 0.1, 0.3],
            "viscosityField": "mu"})",
    };
}

// Three steps (two of them write times) of every function object on `mesh`, into `dir`.
void run(const mesh::PolyMesh& whole, const mesh::PolyMesh& mesh, const std::vector<std::string>& functions,
         const fs::path& dir) {
    Fields f(mesh);
    const auto C = centres(whole, mesh);
    f.set(0.0, C);
    std::vector<std::unique_ptr<algorithm::FunctionObject>> objects;
    for (const auto& json : functions) objects.push_back(numels::test::makeFunction(mesh, f.store, dir, json));
    for (const double t : {0.0, 0.5, 1.0}) {
        f.set(t, C);
        for (auto& o : objects) o->execute(t, t != 0.5);
    }
}

struct Case {
    std::string name;
    bool walled;
    std::string decomposition;
};

std::string slabs() { return R"({"type": "simple", "n": [)" + std::to_string(world().size()) + ", 1, 1]}"; }

void compare(const Case& c) {
    SCOPED_TRACE(c.name);
    const auto& comm = world();
    const auto whole = c.walled ? wallBox() : test::periodicBox();
    const auto local = localMesh(*whole, test::decompose(*whole, c.decomposition, comm.size()), comm);
    if (comm.parallel()) {
        EXPECT_LT(local->nOwnedCells(), whole->nCells());
    }
    const fs::path root = scratch(c.name);
    const fs::path serialDir = root / "whole", localDir = root / ("local" + std::to_string(comm.rank()));
    const auto functions = functionsFor(c.walled);
    if (comm.master()) run(*whole, *whole, functions, serialDir);
    run(*whole, *local, functions, localDir);
    comm.barrier();
    if (!comm.master()) {
        EXPECT_FALSE(fs::exists(localDir)) << "rank " << comm.rank() << " wrote files";
    } else {
        const auto expected = filesUnder(serialDir);
        EXPECT_EQ(filesUnder(localDir), expected);
        // 12 histories and 2 samples of the line.
        EXPECT_EQ(expected.size(), 14u);
        for (const auto& file : expected)
            expectSameFile(serialDir / file, localDir / file, file.parent_path() == "history" ? 12 : 10);
    }
    removeScratch(root);
}

TEST(FunctionObjectsMpi, WalledBoxByMetisWritesTheSerialFiles) { compare({"wallMetis", true, "\"metis\""}); }
TEST(FunctionObjectsMpi, WalledBoxInSlabsWritesTheSerialFiles) { compare({"wallSlabs", true, slabs()}); }
TEST(FunctionObjectsMpi, PeriodicBoxByMetisWritesTheSerialFiles) { compare({"periodicMetis", false, "\"metis\""}); }
TEST(FunctionObjectsMpi, PeriodicBoxInSlabsWritesTheSerialFiles) { compare({"periodicSlabs", false, slabs()}); }

TEST(FunctionObjectsMpi, EachPointIsHeldByOneRankInTheSerialCell) {
    const auto& comm = world();
    const auto whole = wallBox();
    const auto local = localMesh(*whole, test::decompose(*whole, "\"metis\"", comm.size()), comm);
    // Cell centres of the whole mesh, a corner and points on faces between cells too.
    std::vector<Vec3> points;
    for (Index c = 0; c < whole->nCells(); c += 7) points.push_back(whole->geometry().C[c]);
    for (Index f = 0; f < whole->nInternalFaces(); f += 11) points.push_back(whole->geometry().Cf[f]);
    points.push_back(Vec3(1e-9, 1e-9, 1e-9));
    points.push_back(Vec3(0.5, 0.3, 0.81));  // above the top: outside
    const functions::PointCells located = functions::locatePoints(*local, points);
    std::vector<double> holders(points.size()), cell(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        holders[i] = located.cell[i] >= 0 ? 1.0 : 0.0;
        cell[i] = located.cell[i] >= 0 ? local->partition()->globalCell[located.cell[i]] : 0.0;
    }
    comm.sum(holders);
    comm.sum(cell);
    std::vector<double> onMaster(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) onMaster[i] = located.cell[i] >= 0 && comm.master() ? 1.0 : 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        SCOPED_TRACE("point " + std::to_string(i));
        const Index serial = fields::findCell(*whole, points[i]);
        EXPECT_EQ(located.inMesh[i], serial >= 0);
        EXPECT_EQ(holders[i], serial >= 0 ? 1.0 : 0.0);
        if (serial < 0 || cell[i] == static_cast<double>(serial)) continue;
        // Another cell only where two centres are as near, within round-off
        // (a point on a face of the uniform direction), and it holds the point.
        const auto other = static_cast<Index>(cell[i]);
        const auto& C = whole->geometry().C;
        EXPECT_TRUE(fields::cellContains(*whole, other, points[i]));
        EXPECT_NEAR((C[other] - points[i]).norm(), (C[serial] - points[i]).norm(), 1e-12);
    }
    // Some point is another rank's, so that the samples' reduction is tested.
    if (comm.parallel()) {
        double mine = 0;
        for (double v : onMaster) mine += v;
        EXPECT_LT(comm.max(mine), static_cast<double>(points.size() - 1));
    }
}

// The message `json` gives on `mesh`, or "" if it builds and runs a step.
std::string errorOf(const mesh::PolyMesh& whole, const mesh::PolyMesh& mesh, const std::string& json,
                    const fs::path& dir, std::optional<double> resumeAfter = {}) {
    Fields f(mesh);
    f.set(0.0, centres(whole, mesh));
    try {
        numels::test::makeFunction(mesh, f.store, dir, json, resumeAfter)->execute(0.0, true);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(FunctionObjectsMpi, InputErrorsAreTheSerialOnesOnEveryRank) {
    const auto& comm = world();
    const auto whole = wallBox();
    const auto local = localMesh(*whole, test::decompose(*whole, slabs(), comm.size()), comm);
    const fs::path root = scratch("errors");
    const fs::path dir = root / ("local" + std::to_string(comm.rank()));
    for (const std::string json : {
             R"({"type": "probes", "name": "p", "fields": ["alpha"], "points": [[0.5, 0.3, 0.4], [0.5, 0.3, 0.9]]})",
             R"({"type": "lineSample", "name": "l", "fields": ["U"], "start": [-0.5, 0.3, 0.4],
                 "end": [0.5, 0.3, 0.4]})",
             R"({"type": "surfaceFieldValue", "name": "s", "patches": ["inlet", "halo"]})",
             R"({"type": "forces", "name": "f", "patches": ["hal.*"], "centreOfRotation": [0, 0, 0]})",
             R"({"type": "forces", "name": "f", "patches": ["halo"], "centreOfRotation": [0, 0, 0]})",
             R"({"type": "interfaceHeight", "name": "h", "points": [[1.5, 0.3, 0.2]]})",
             R"({"type": "interfaceFront", "name": "b", "bandPoint": [0, 0.24, 0], "bandNormal": [0, 1, 0],
                 "bandHalfWidth": 0.01})",
         }) {
        SCOPED_TRACE(json);
        const std::string serial = errorOf(*whole, *whole, json, root / "whole");
        EXPECT_FALSE(serial.empty());
        EXPECT_EQ(errorOf(*whole, *local, json, dir), serial);
    }
    // A history resumed with other columns: rank 0 finds it, every rank
    // stops with its message (which names rank 0's file).
    const std::string json = R"({"type": "phaseVolume", "name": "water"})";
    const fs::path resumed = root / "resumed";
    if (comm.master()) {
        fs::create_directories(resumed / "history");
        std::ofstream(resumed / "history" / "water.csv") << "t [s],something else\n0,1\n";
    }
    comm.barrier();
    const std::string serial = comm.master() ? errorOf(*whole, *whole, json, resumed, 0.0) : "";
    const std::string distributed = errorOf(*whole, *local, json, resumed, 0.0);
    EXPECT_NE(distributed.find("its columns differ"), std::string::npos) << distributed;
    if (comm.master()) {
        EXPECT_EQ(distributed, serial);
    }
    removeScratch(root);
}

}  // namespace
}  // namespace numels::parallel
