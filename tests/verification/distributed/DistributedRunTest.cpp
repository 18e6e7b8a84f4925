// A case run on N MPI ranks gives what it gives on one process: the lid-driven
// cavity and the periodic Taylor-Green vortex (incompressible), the 2-D and
// 3-D dam breaks, a swaying, turning tank on a moving mesh and a floating box
// (two-phase, CICSAM) and the shear flow (alpha transport, CICSAM), decomposed by metis
// and by simple slabs. Run under mpirun on 1, 2 and 4 ranks (CMakeLists.txt): rank 0 runs
// the case on its whole mesh alone, then every rank runs it distributed, and
// rank 0 compares.
//
// The linear solvers differ between the two by design: the distributed
// preconditioner is block Jacobi (DIC on each rank's block) and alpha's
// Gauss-Seidel sweep relaxes each rank's cells, so the iterates differ and
// the two runs agree to the solvers' tolerance, not to the bit. The runs set
// every tolerance to 1e-12 and compare at 1e-8 relative (to the field's or
// the history column's largest magnitude, at least 1e-6; the shear flow at
// 1e-7, see its test):
//   * every field written at the end (U, p or p_rgh, alpha), gathered to rank 0;
//   * every column of every CSV file (the mode's history and those of the
//     cases' function objects: line samples, probes, gauges; these against
//     at least a hundredth of the file's largest value) but the solvers'
//     iteration counts and residuals and the continuity error (which
//     measure the solvers' convergence, not the flow);
//   * the same file names under output/ (rank 0 writes what one process does).
#include "CaseRunner.hpp"
#include "TestFolder.hpp"

#include "parallel/CollectiveError.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/FieldGather.hpp"
#include "parallel/RunMeshes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace numels::verification {
namespace {

namespace fs = std::filesystem;

constexpr double defaultTolerance = 1e-8;

bool measuresTheSolver(const std::string& column) {
    for (const char* word : {"iterations", "residual", "continuity"})
        if (column.find(word) != std::string::npos) return true;
    return false;
}

/// The CSV files agree column by column. `sampled` files (a function
/// object's samples of a field) measure a column against at least a
/// hundredth of the file's largest value: a sample small beside the field it
/// samples (U_y on the cavity's vertical centreline) carries the field's error.
void expectSameCsv(const fs::path& serial, const fs::path& distributed, double tolerance, bool sampled) {
    SCOPED_TRACE(distributed.string());
    const auto a = ReferenceTable::read(serial), b = ReferenceTable::read(distributed);
    ASSERT_EQ(a.columns, b.columns);
    ASSERT_EQ(a.rows.size(), b.rows.size());
    ASSERT_GE(a.rows.size(), 3u);
    double fileScale = 0;
    for (const auto& row : a.rows)
        for (double v : row) fileScale = std::max(fileScale, std::abs(v));
    const double floor = sampled ? std::max(1e-6, 1e-2 * fileScale) : 1e-6;
    int compared = 0;
    for (std::size_t k = 0; k < a.columns.size(); ++k) {
        if (measuresTheSolver(a.columns[k])) continue;
        double scale = 0, diff = 0;
        for (std::size_t i = 0; i < a.rows.size(); ++i) {
            scale = std::max(scale, std::abs(a.rows[i][k]));
            diff = std::max(diff, std::abs(a.rows[i][k] - b.rows[i][k]));
        }
        // Columns that are round-off themselves (alphaMin, the relative volume
        // change, both about 1e-16) are measured against the floor instead.
        EXPECT_LE(diff, tolerance * std::max(scale, floor)) << "column " << a.columns[k];
        ++compared;
    }
    EXPECT_GE(compared, sampled ? 1 : 3);  // a residuals history has only its time left
}

std::set<fs::path> filesUnder(const fs::path& dir) {
    std::set<fs::path> out;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) out.insert(fs::relative(e.path(), dir));
    return out;
}

/// Runs `caseName` with `set` on one process (rank 0) and on every rank, and
/// compares; `fields` are compared at the end, `mode` is the history's name.
template <class Run>
void expectSerialResults(const std::string& caseName, std::vector<std::string> set,
                         const std::vector<std::string>& fields, const std::string& label,
                         double tolerance = defaultTolerance) {
    plugins();  // the mpi communicator among them
    const auto& comm = parallel::world();
    const std::string base = parallel::firstMessage(comm, comm.master() ? (testFolder() / label).string() : "");
    set.push_back("output.fields=" + nlohmann::json(fields).dump());
    std::unique_ptr<Run> serial;
    if (comm.master()) {
        serial = std::make_unique<Run>(caseName, set, fs::path(base) / "serial" / "output");
        serial->loop->run();
    }
    const algorithm::Case theCase(casesDir() / caseName, set, plugins());
    const auto meshes = parallel::distributeMesh(theCase.buildMesh(), theCase.dict(), comm);
    io::Log log;
    log.setQuiet(true);
    const fs::path out = fs::path(base) / "ranks" / "output";
    algorithm::TimeLoop loop(theCase, meshes.solved(), out, log, false, std::nullopt, meshes.written());
    loop.run();
    if (comm.parallel()) {
        EXPECT_NE(meshes.solved().partition(), nullptr);
        EXPECT_LT(meshes.solved().nOwnedCells(), serial ? serial->mesh->nCells() : meshes.solved().nOwnedCells() + 1);
    }

    const parallel::FieldGather gather(meshes.solved());
    for (const auto& name : fields) {
        const auto local = loop.mode().fieldArrays({name});
        ASSERT_EQ(local.size(), 1u) << name;
        const auto whole = gather.cells(local[0].values, local[0].nComponents);
        if (!comm.master()) continue;
        const auto reference = serial->loop->mode().fieldArrays({name});
        ASSERT_EQ(whole.size(), reference[0].values.size()) << name;
        double scale = 0, diff = 0;
        for (std::size_t i = 0; i < whole.size(); ++i) {
            scale = std::max(scale, std::abs(reference[0].values[i]));
            diff = std::max(diff, std::abs(whole[i] - reference[0].values[i]));
        }
        EXPECT_LE(diff, tolerance * scale) << name << ": max |difference| " << diff << ", max |value| " << scale;
        EXPECT_GT(scale, 0) << name;
    }
    if (!comm.master()) return;
    EXPECT_EQ(serial->loop->steps(), loop.steps());
    const fs::path serialOut = fs::path(base) / "serial" / "output";
    std::set<fs::path> a = filesUnder(serialOut), b = filesUnder(out);
    EXPECT_EQ(a, b);
    for (const auto& f : a)
        if (f.extension() == ".csv" && b.count(f))
            expectSameCsv(serialOut / f, out / f, tolerance, f != fs::path("history") / (serial->loop->mode().historyName() + ".csv"));
}

const std::vector<std::string> tightSolvers{
    R"(solvers.U={"type":"bicgstab","tolerance":1e-12})",
    R"(solvers.alpha={"tolerance":1e-12,"maxIterations":200})"};


std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

const std::vector<std::string> decompositions{R"(decomposition="metis")", R"(decomposition={"type":"simple"})"};

/// expectSerialResults once with each decomposition, in folders <case>-0, <case>-1.
template <class Run>
void expectSerialResultsOnEachDecomposition(const std::string& caseName, const std::vector<std::string>& set,
                                            const std::vector<std::string>& fields,
                                            double tolerance = defaultTolerance) {
    for (std::size_t i = 0; i < decompositions.size(); ++i) {
        SCOPED_TRACE(decompositions[i]);
        expectSerialResults<Run>(caseName, with(set, {decompositions[i]}), fields, caseName + "-" + std::to_string(i),
                                 tolerance);
    }
}

TEST(DistributedRun, CavityGivesTheSerialResults) {
    expectSerialResultsOnEachDecomposition<FlowRun>(
        "cavity",
        {"mesh.blocks.0.cells=[24,24,1]", R"(solvers.U={"type":"bicgstab","tolerance":1e-12})",
         R"(solvers.p={"type":"pcg","preconditioner":"DIC","tolerance":1e-12})", "time.endTime=0.2",
         "time.writeInterval=0.1"},
        {"U", "p"});
}

// Both periodic pairs cut by the decomposition: a pair's faces are internal
// faces of the whole mesh, and so faces between two ranks like any other.
TEST(DistributedRun, PeriodicTaylorGreenGivesTheSerialResults) {
    expectSerialResultsOnEachDecomposition<FlowRun>(
        "taylorGreen",
        {"mesh.blocks.0.cells=[16,16,1]", R"(solvers.p={"type":"pcg","preconditioner":"DIC","tolerance":1e-12})",
         "time.endTime=0.1", "time.writeInterval=0.05"},
        {"U", "p"});
}

TEST(DistributedRun, DamBreakGivesTheSerialResults) {
    expectSerialResultsOnEachDecomposition<TwoPhaseRun>(
        "damBreak",
        with(tightSolvers, {"mesh.blocks.0.cells=[40,15,1]",
                            R"(solvers.p_rgh={"type":"pcg","preconditioner":"DIC","tolerance":1e-12})",
                            "time.endTime=0.05", "time.writeInterval=0.025"}),
        {"U", "p_rgh", "alpha"});
}

// 3-D, with an open roof (the atmosphere's total-pressure and inletOutlet
// conditions) and a box in the tank; half the case's resolution (6 300
// cells); p_rgh by pcg with BoomerAMG over the whole distributed matrix.
TEST(DistributedRun, DamBreak3DGivesTheSerialResults) {
    expectSerialResults<TwoPhaseRun>(
        "damBreak3D",
        with(tightSolvers, {"mesh.refinement=0.5", R"(solvers.p_rgh={"type":"pcg","preconditioner":"AMG","tolerance":1e-12})",
                            "time.endTime=0.03", "time.writeInterval=0.015"}),
        {"U", "p_rgh", "alpha"}, "damBreak3D");
}

// A moving mesh: the half-full still-water tank swaying and turning in its plane
// (prescribed), so that its water sloshes; every rank places its part alike.
// Compared at 1e-7 (measured 4.5e-8 on 2 ranks): as in the shear flow below,
// alpha's weights are frozen at an iterate that depends on the sweep's order.
TEST(DistributedRun, SwayingAndTurningTankGivesTheSerialResults) {
    expectSerialResultsOnEachDecomposition<TwoPhaseRun>(
        "stillWater",
        with(tightSolvers,
             {R"(motion={"type":"prescribed","centre":[0.5,0.5,0],"sway":{"type":"sine","amplitude":0.02,"period":0.7,"phase":90},"yaw":{"type":"sine","amplitude":4,"period":0.6,"phase":90}})",
              R"(solvers.p_rgh={"type":"pcg","preconditioner":"DIC","tolerance":1e-12})", "time.endTime=0.1",
              "time.writeInterval=0.05"}),
        {"U", "p_rgh", "alpha"}, 1e-7);
}

// A free body: the box of cases/floatingBox, heave free, its loads summed
// over the ranks and its coupling iterations the same on each (2 measured
// by hand: the history to 1e-11).
TEST(DistributedRun, FloatingBoxGivesTheSerialResults) {
    expectSerialResults<TwoPhaseRun>(
        "floatingBox",
        with(tightSolvers, {R"(solvers.p_rgh={"type":"pcg","preconditioner":"DIC","tolerance":1e-12})",
                            "time.endTime=0.05", "time.writeInterval=0.025"}),
        {"U", "p_rgh", "alpha"}, "floatingBox", 1e-7);
}

// CICSAM's weights switch with the iterate (NVD), and the shear flow's 50
// weight updates end before the implicit iterations reach 1e-12: the weights
// are frozen at an iterate that differs with the sweep's order, so the ranks
// solve a problem slightly different from the serial one. Measured: alpha
// within 2.5e-8 of the serial field on 4 ranks; compared at 1e-7.
TEST(DistributedRun, ShearFlowGivesTheSerialResults) {
    expectSerialResultsOnEachDecomposition<AlphaRun>(
        "shearFlow",
        {"mesh.blocks.0.cells=[32,32,1]", R"(solvers.alpha={"tolerance":1e-12,"maxIterations":200})",
         "time.endTime=0.1", "time.writeInterval=0.05"},
        {"alpha"}, 1e-7);
}

}  // namespace
}  // namespace numels::verification
