// A run that diverges stops with the step, the field or solver and where it
// happened, and leaves the last good state in output/lastGood.vtu. The case:
// the 45-degree skewed cavity with the orthogonalCorrection split, whose
// deferred correction does not converge on this mesh, iterated 30 times.
#include "CaseRunner.hpp"
#include "InputError.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

namespace numels::verification {
namespace {

TEST(FailedRun, DivergenceStopsWithWhereAndTheLastGoodState) {
    FlowRun r("skewedCavity", {"mesh.blocks.0.cells=[16,16,1]", "schemes.nonOrthogonalCorrection=orthogonalCorrection",
                               "solvers.nNonOrthogonalCorrectors=30", "time.endTime=2", "output.functions=[]"});
    const auto lastGood = r.outputDir / "lastGood.vtu";
    ASSERT_FALSE(std::filesystem::exists(lastGood));  // the run's folder is new
    std::string message;
    try {
        r.run();
    } catch (const RunError& e) {
        message = e.what();
    }
    ASSERT_FALSE(message.empty()) << "the run did not stop";
    EXPECT_TRUE(std::regex_search(message, std::regex(R"(^step [0-9]+ \(t = [^)]*\): )"))) << message;
    EXPECT_TRUE(message.find("not finite") != std::string::npos) << message;
    EXPECT_TRUE(message.find("the last good state (t = ") != std::string::npos) << message;
    EXPECT_TRUE(message.find(lastGood.string()) != std::string::npos) << message;
    ASSERT_TRUE(std::filesystem::exists(lastGood));
    EXPECT_GT(std::filesystem::file_size(lastGood), 1000u);
    // The solver's fields are those of the last good state: finite.
    for (Index c = 0; c < r.mesh->nCells(); ++c) {
        ASSERT_TRUE(r.solver->U()[c].allFinite()) << "cell " << c;
        ASSERT_TRUE(std::isfinite(r.solver->p()[c])) << "cell " << c;
    }
}

}  // namespace
}  // namespace numels::verification
