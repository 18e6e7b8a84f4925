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
#include <string>
#include <vector>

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

// time.writeControl: a fixed step shortened to land on a write time is a note
// in the log (adjustableRunTime, the default); runTime keeps the step asked for.
std::vector<double> deltaTs(const std::filesystem::path& history) {
    std::ifstream in(history);
    std::string row;
    std::getline(in, row);  // header
    std::vector<double> dt;
    while (std::getline(in, row)) dt.push_back(std::stod(row.substr(row.find(',') + 1)));
    return dt;
}

TEST(RunLog, AFixedStepShortenedForAWriteTimeIsNoted) {
    const std::vector<std::string> set{"mesh.blocks.0.cells=[16,16,1]", "time.adjustTimeStep=false", "time.deltaT=0.007",
                                       "time.writeInterval=0.01", "time.endTime=0.03"};
    AlphaRun adjusted("shearFlow", set, freshDir("adjustableRunTime"));
    adjusted.loop->run();
    const std::string log = readLog(adjusted.outputDir);
    EXPECT_NE(log.find("note: step 2 is 0.003 s, not the fixed 0.007 s, to land on a write or end time"), std::string::npos) << log;

    auto keep = set;
    keep.push_back("time.writeControl=runTime");
    AlphaRun kept("shearFlow", keep, freshDir("runTime"));
    kept.loop->run();
    // Only the last step is shortened, to land on endTime.
    const std::string keptLog = readLog(kept.outputDir);
    const auto note = keptLog.find("note: step 5 is 0.002 s, not the fixed 0.007 s");
    EXPECT_NE(note, std::string::npos) << keptLog;
    EXPECT_EQ(keptLog.find("not the fixed"), keptLog.find("not the fixed", note)) << keptLog;
    EXPECT_EQ(keptLog.find("not the fixed", note + 40), std::string::npos) << keptLog;
    const auto dt = deltaTs(kept.outputDir / "history" / "alpha.csv");
    ASSERT_EQ(dt.size(), 5u);  // 4 x 0.007, then 0.002 to land on endTime
    for (std::size_t i = 0; i + 1 < dt.size(); ++i) EXPECT_NEAR(dt[i], 0.007, 1e-15) << "step " << i + 1;
    EXPECT_NEAR(dt.back(), 0.002, 1e-12);
}

}  // namespace
}  // namespace numels::verification
