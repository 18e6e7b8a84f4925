#include "time/TimeControl.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace numels {
namespace {

time::TimeControl control(const std::string& json) { return time::TimeControl(Dict::parse(json, "case.json")); }

TEST(TimeControl, FixedStepsLandOnWriteTimesAndEnd) {
    auto t = control(R"({"endTime": 1, "deltaT": 0.3, "writeInterval": 0.5})");
    std::vector<double> writes;
    while (t.running()) {
        t.chooseDeltaT(0.1);
        t.advance();
        if (t.writeTime()) writes.push_back(t.time());
    }
    ASSERT_EQ(writes.size(), 2u);
    EXPECT_NEAR(writes[0], 0.5, 1e-12);
    EXPECT_NEAR(writes[1], 1.0, 1e-12);
}

TEST(TimeControl, RunTimeWriteControlKeepsTheFixedStep) {
    // 0.007 s steps with writes every 0.01 s: adjustableRunTime shortens steps
    // to land on 0.01 and 0.02; runTime keeps 0.007 and writes at the first
    // step past each write time; both land on endTime.
    auto adjustable = control(R"({"endTime": 0.03, "deltaT": 0.007, "writeInterval": 0.01})");
    auto run = control(R"({"endTime": 0.03, "deltaT": 0.007, "writeInterval": 0.01, "writeControl": "runTime"})");
    std::vector<double> steps, writes;
    bool shortened = false;
    while (adjustable.running()) {
        adjustable.chooseDeltaT(0.1);
        shortened = shortened || adjustable.shortenedFixedStep();
        adjustable.advance();
    }
    EXPECT_TRUE(shortened);
    while (run.running()) {
        run.chooseDeltaT(0.1);
        steps.push_back(run.deltaT());
        run.advance();
        if (run.writeTime()) writes.push_back(run.time());
    }
    ASSERT_EQ(steps.size(), 5u);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(steps[i], 0.007) << i;
    EXPECT_NEAR(steps[4], 0.002, 1e-12);  // the last step lands on endTime
    ASSERT_EQ(writes.size(), 3u);
    EXPECT_NEAR(writes[0], 0.014, 1e-12);
    EXPECT_NEAR(writes[1], 0.021, 1e-12);
    EXPECT_NEAR(writes[2], 0.03, 1e-12);
}

TEST(TimeControl, FixedStepsLeaveNoSliverBeforeAWriteTime) {
    // 5 steps of 0.2 would end 1e-7 short of the write time: the fifth step takes it in.
    auto t = control(R"({"endTime": 2, "deltaT": 0.2, "writeInterval": 1.0000001})");
    double smallest = 1e300;
    while (t.running()) {
        t.chooseDeltaT(0.1);
        smallest = std::min(smallest, t.deltaT());
        t.advance();
    }
    EXPECT_GT(smallest, 0.19);
    EXPECT_NEAR(t.time(), 2.0, 1e-12);
}

TEST(TimeControl, AdjustableStepKeepsTheCourantNumberAndGrowsAtMostTwentyPercent) {
    auto t = control(R"({"endTime": 100, "deltaT": 0.01, "writeInterval": 100, "adjustTimeStep": true, "maxCourant": 0.5})");
    t.chooseDeltaT(0.1);  // Co 0.1 at dt 0.01: dt may grow, but by 20% at most
    EXPECT_NEAR(t.deltaT(), 0.012, 1e-6);
    t.advance();
    t.chooseDeltaT(1.0);  // Co 1 at dt 0.012: halve it
    EXPECT_NEAR(t.deltaT(), 0.006, 1e-6);
}

TEST(TimeControl, RejectsNonPositiveSteps) {
    EXPECT_THROW(control(R"({"endTime": 1, "deltaT": 0, "writeInterval": 0.5})"), InputError);
    EXPECT_THROW(control(R"({"endTime": 1, "deltaT": 0.1})"), InputError);
}

}  // namespace
}  // namespace numels
