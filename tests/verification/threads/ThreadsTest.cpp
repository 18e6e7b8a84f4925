// Threads change nothing: the lid-driven cavity (incompressible, pcg and
// cholmod for p), the dam break (two-phase, CICSAM, coarse and short) and the
// shear flow (alpha transport, CICSAM) run on 2 threads write the same files
// as on 1 thread, byte for byte: every history CSV (residuals, iterations,
// Courant numbers, volumes, function objects), every field file and the
// checkpoint, and end with the same fields to the bit. That holds because the
// cell sums gather over each cell's faces in face order (fvm/CellGather.hpp),
// the global sums add fixed chunks in order (parallel/ThreadReduce.hpp) and the
// coloured Gauss-Seidel sweep of alpha orders its cells by the mesh only;
// nothing in a run depends on the thread count. (`numels run --threads 2`
// sets the same count: solvers/numels/RunCommand.cpp.) Meshes are larger than
// parallel::grain cells, so the loops do run on two threads.
#include "CaseRunner.hpp"
#include "TestFolder.hpp"

#include "parallel/Threads.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace numels::verification {
namespace {

namespace fs = std::filesystem;

std::string contents(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Every regular file under dir, relative to it.
std::set<fs::path> filesUnder(const fs::path& dir) {
    std::set<fs::path> out;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) out.insert(fs::relative(e.path(), dir));
    return out;
}

/// Same file names and the same bytes in each, but for the log (its header
/// has the date, its progress lines the wall time).
void expectSameOutput(const fs::path& one, const fs::path& two) {
    const auto files = filesUnder(one);
    ASSERT_EQ(files, filesUnder(two));
    int compared = 0;
    for (const auto& f : files) {
        if (f.filename().string().find("log") != std::string::npos) continue;
        SCOPED_TRACE(f.string());
        EXPECT_TRUE(contents(one / f) == contents(two / f)) << "differs between 1 and 2 threads";
        ++compared;
    }
    EXPECT_GT(compared, 2);
}

template <class Values> bool sameBits(const Values& a, const Values& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
}

/// The case run to its end (fields written) on `threads` threads, into testFolder()/<label><threads>.
template <class Run>
std::unique_ptr<Run> runOn(int threads, const std::string& caseName, const std::vector<std::string>& set,
                           const std::string& label) {
    parallel::setThreadCount(threads);
    auto r = std::make_unique<Run>(caseName, set, testFolder() / (label + std::to_string(threads)) / "output");
    r->loop->run();
    parallel::setThreadCount(1);
    return r;
}

TEST(Threads, CavityOnTwoThreadsWritesTheSameFilesAsOnOne) {
    for (const std::string p : {R"(solvers.p={"type":"pcg","preconditioner":"DIC","tolerance":1e-8})",
                                R"(solvers.p={"type":"cholmod"})"}) {
        SCOPED_TRACE(p);
        const std::vector<std::string> set{"mesh.blocks.0.cells=[72,72,1]", p, "time.endTime=0.1",
                                           "time.writeInterval=0.05"};
        const std::string label = p.find("pcg") != std::string::npos ? "cavityPcg" : "cavityCholmod";
        const auto one = runOn<FlowRun>(1, "cavity", set, label);
        const auto two = runOn<FlowRun>(2, "cavity", set, label);
        ASSERT_GT(one->mesh->nCells(), parallel::grain);
        EXPECT_GT(one->loop->steps(), 5);
        EXPECT_TRUE(sameBits(one->solver->U().values(), two->solver->U().values()));
        EXPECT_TRUE(sameBits(one->solver->p().values(), two->solver->p().values()));
        expectSameOutput(one->outputDir, two->outputDir);
    }
}

TEST(Threads, DamBreakOnTwoThreadsWritesTheSameFilesAsOnOne) {
    // The case's 112 x 42 cells (5 chunks of the alpha sweep), to t = 0.02 s.
    const std::vector<std::string> set{"time.endTime=0.02", "time.writeInterval=0.01"};
    const auto one = runOn<TwoPhaseRun>(1, "damBreak", set, "damBreak");
    const auto two = runOn<TwoPhaseRun>(2, "damBreak", set, "damBreak");
    ASSERT_GT(one->mesh->nCells(), parallel::grain);
    EXPECT_GT(one->loop->steps(), 10);
    EXPECT_TRUE(sameBits(one->solver->alpha().values(), two->solver->alpha().values()));
    EXPECT_TRUE(sameBits(one->solver->U().values(), two->solver->U().values()));
    expectSameOutput(one->outputDir, two->outputDir);
}

TEST(Threads, ShearFlowOnTwoThreadsWritesTheSameFilesAsOnOne) {
    const std::vector<std::string> set{"mesh.blocks.0.cells=[72,72,1]", "time.endTime=0.05", "time.writeInterval=0.025"};
    const auto one = runOn<AlphaRun>(1, "shearFlow", set, "shearFlow");
    const auto two = runOn<AlphaRun>(2, "shearFlow", set, "shearFlow");
    ASSERT_GT(one->mesh->nCells(), parallel::grain);
    EXPECT_GT(one->loop->steps(), 10);
    EXPECT_TRUE(sameBits(one->solver->alpha().values(), two->solver->alpha().values()));
    expectSameOutput(one->outputDir, two->outputDir);
}

}  // namespace
}  // namespace numels::verification
