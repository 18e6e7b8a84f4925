// What a run says goes to output/log.txt as well as the terminal: a linear
// solve that stops at its iteration limit is a warning with the step and
// time, and a run that stops on non-finite values leaves its message there.
#include "CaseRunner.hpp"
#include "TestFolder.hpp"
#include "InputError.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace numels::verification {
namespace {

std::string readLog(const std::filesystem::path& outputDir) {
    std::ifstream in(outputDir / "log.txt");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::filesystem::path freshDir(const std::string& name) {
    return testFolder() / name / "output";  // the test's own folder, new for each test
}

TEST(RunLog, AnUnconvergedSolveIsAWarningWithStepAndTime) {
    FlowRun r("cavity",
              {"mesh.blocks.0.cells=[16,16,1]", "time.endTime=0.1", "time.writeInterval=0.1",
               R"(solvers.U={"type":"bicgstab","tolerance":1e-30,"maxIter":1})", "output.functions=[]"},
              freshDir("unconverged"));
    r.loop->run();
    const std::string log = readLog(r.outputDir);
    EXPECT_NE(log.find("warning: step 1, t = 0.005 s: the U solve did not converge (1 iterations"), std::string::npos)
        << log;
    EXPECT_NE(log.find("linear solves did not converge"), std::string::npos) << log;
}

TEST(RunLog, AConvergedRunHasNoWarning) {
    FlowRun r("cavity", {"mesh.blocks.0.cells=[16,16,1]", "time.endTime=0.1", "time.writeInterval=0.1",
                         "output.functions=[]"},
              freshDir("converged"));
    r.loop->run();
    EXPECT_EQ(readLog(r.outputDir).find("warning"), std::string::npos);
}

TEST(RunLog, ARunStoppedOnNonFiniteValuesSaysSoInTheLog) {
    FlowRun r("skewedCavity", {"mesh.blocks.0.cells=[16,16,1]", "schemes.nonOrthogonalCorrection=orthogonalCorrection",
                               "solvers.nNonOrthogonalCorrectors=30", "time.endTime=2", "output.functions=[]"},
              freshDir("diverged"));
    EXPECT_THROW(r.loop->run(), RunError);
    EXPECT_NE(readLog(r.outputDir).find("run stopped: step "), std::string::npos);
}

}  // namespace
}  // namespace numels::verification
