// What a run writes: a write at the end time that falls between two write
// times gets a file of its own (it used to overwrite the previous one).
#include "CaseRunner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace numels::verification {
namespace {

TEST(RunOutput, EndTimeBetweenWriteTimesGetsItsOwnFile) {
    FlowRun r("taylorGreen", {"mesh.blocks.0.cells=[8,8,1]", "time.endTime=0.3", "time.writeInterval=0.25",
                              "output.functions=[]"});
    const auto& dir = r.outputDir;
    r.loop->run();
    for (const char* f : {"vtk/case_000000.vtu", "vtk/case_000001.vtu", "vtk/case_000002.vtu"})
        EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
    EXPECT_FALSE(std::filesystem::exists(dir / "vtk/case_000003.vtu"));
    std::ifstream in(dir / "case.pvd");
    std::stringstream text;
    text << in.rdbuf();
    for (const char* entry : {"timestep=\"0\" group=\"\" part=\"0\" file=\"vtk/case_000000.vtu\"",
                              "timestep=\"0.25\" group=\"\" part=\"0\" file=\"vtk/case_000001.vtu\"",
                              "timestep=\"0.3\" group=\"\" part=\"0\" file=\"vtk/case_000002.vtu\""})
        EXPECT_NE(text.str().find(entry), std::string::npos) << entry << "\n" << text.str();
}

}  // namespace
}  // namespace numels::verification
