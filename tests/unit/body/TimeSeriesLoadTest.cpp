// The force `timeSeries` against hand values: linear interpolation between
// the rows of a CSV file, held before the first and after the last, body axes
// turning with the body, a file found from the folder of its case.json or by
// an absolute path; a missing file, a bad header, a wrong column count, a bad
// number, times out of order and a file without rows are input errors that
// name the file and line.
#include "InputError.hpp"
#include "body/ForceModel.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

namespace numels::body {
namespace {

namespace fs = std::filesystem;

class StillWater : public FlowView {
public:
    Vec3 velocity(const Vec3&) const override { return Vec3::Zero(); }
    double density(const Vec3&) const override { return 998.2; }
};

// A case folder of its own for each test, with a case.json path for the dictionary.
class TimeSeriesLoadTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::path(::testing::TempDir()) / (std::string("numels_timeSeries_") + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "loads");
    }
    void TearDown() override { fs::remove_all(dir_); }

    void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
    std::unique_ptr<ForceModel> make(const std::string& json) const {
        return registry::Registry<ForceModel>::instance().create({"hull"},
                                                                 Dict::parse(json, (dir_ / "case.json").string()));
    }
    std::string errorOf(const std::string& json) const {
        try {
            make(json);
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    }

    fs::path dir_;
};

const std::string header = "t, Fx, Fy, Fz, Mx, My, Mz\n";

Wrench at(const ForceModel& model, double t, const RigidBodyState& s = {}) { return model.compute(s, t, StillWater()); }

void expectLoad(const Wrench& w, const Vec3& force, const Vec3& moment) {
    EXPECT_LT((w.force - force).norm(), 1e-12) << w.force.transpose();
    EXPECT_LT((w.moment - moment).norm(), 1e-12) << w.moment.transpose();
}

TEST_F(TimeSeriesLoadTest, InterpolatesLinearlyAndHoldsAtTheEnds) {
    write("loads/towline.csv", header + "0, 0, 0, 0, 0, 0, 0\n2, 10, -4, 6, 1, 2, 3\n4, 10, 0, 0, 0, 0, -3\n");
    const auto load = make(R"({"type": "timeSeries", "file": "loads/towline.csv"})");
    expectLoad(at(*load, 1.0), Vec3(5, -2, 3), Vec3(0.5, 1, 1.5));
    expectLoad(at(*load, 2.0), Vec3(10, -4, 6), Vec3(1, 2, 3));
    expectLoad(at(*load, 3.5), Vec3(10, -1, 1.5), Vec3(0.25, 0.5, -1.5));
    expectLoad(at(*load, -1.0), Vec3::Zero(), Vec3::Zero());             // before the first row: the first
    expectLoad(at(*load, 100.0), Vec3(10, 0, 0), Vec3(0, 0, -3));        // after the last: the last
    // Inertial axes by default: the body's turn changes nothing.
    RigidBodyState yawed;
    yawed.orientation = RigidBodyState::fromRollPitchYaw(Vec3(0, 0, std::numbers::pi / 2));
    expectLoad(at(*load, 2.0, yawed), Vec3(10, -4, 6), Vec3(1, 2, 3));
}

TEST_F(TimeSeriesLoadTest, BodyAxesTurnWithTheBody) {
    write("body.csv", header + "0, 1, 0, 0, 0, 1, 0\n");
    const auto load = make(R"({"type": "timeSeries", "file": "body.csv", "frame": "body"})");
    RigidBodyState yawed;
    yawed.orientation = RigidBodyState::fromRollPitchYaw(Vec3(0, 0, std::numbers::pi / 2));
    expectLoad(at(*load, 5.0, yawed), Vec3(0, 1, 0), Vec3(-1, 0, 0));
}

TEST_F(TimeSeriesLoadTest, HeaderWithUnitsCommentsAndAnAbsolutePath) {
    write("measured.csv", "# tank test 12, run 3\n\ntime [s],Fx [N],Fy (N),fz,Mx [N m],My,MZ\r\n"
                          "0,1,2,3,4,5,6\r\n# a comment between rows\n1.5e0,4,5,6,7,8,9\r\n\n");
    const std::string json = R"({"type": "timeSeries", "file": ")" + (dir_ / "measured.csv").string() + "\"}";
    // An absolute file is found whatever folder the case.json is in.
    const auto load = registry::Registry<ForceModel>::instance().create({"hull"}, Dict::parse(json, "/elsewhere/case.json"));
    expectLoad(at(*load, 0.75), Vec3(2.5, 3.5, 4.5), Vec3(5.5, 6.5, 7.5));
}

TEST_F(TimeSeriesLoadTest, MissingFileNamesWhereItWasLooked) {
    const std::string e = errorOf(R"({"type": "timeSeries", "file": "loads/nothere.csv"})");
    EXPECT_NE(e.find("file: cannot open \"" + (dir_ / "loads/nothere.csv").string() + "\""), std::string::npos) << e;
    EXPECT_NE(e.find("a relative file is taken from the folder of"), std::string::npos) << e;
    EXPECT_NE(errorOf(R"({"type": "timeSeries", "file": "loads"})").find("cannot open"), std::string::npos);  // a folder
    EXPECT_NE(errorOf(R"({"type": "timeSeries"})").find("missing required key \"file\""), std::string::npos);
}

TEST_F(TimeSeriesLoadTest, BadFilesAreInputErrorsAtTheirLine) {
    write("order.csv", header + "0,0,0,0,0,0,0\n2,1,1,1,1,1,1\n# note\n1.5,2,2,2,2,2,2\n");
    EXPECT_NE(errorOf(R"({"type": "timeSeries", "file": "order.csv"})")
                  .find("order.csv:5: time 1.5 s is out of time order (after 2 s on line 3); the times must increase"),
              std::string::npos)
        << errorOf(R"({"type": "timeSeries", "file": "order.csv"})");
    write("repeat.csv", header + "0,0,0,0,0,0,0\n0,1,1,1,1,1,1\n");
    EXPECT_NE(errorOf(R"({"type": "timeSeries", "file": "repeat.csv"})").find("repeat.csv:3: time 0 s is out of time order"),
              std::string::npos);
    write("columns.csv", header + "0,0,0,0,0,0,0\n1,1,1,1,1,1\n");
    EXPECT_NE(errorOf(R"({"type": "timeSeries", "file": "columns.csv"})")
                  .find("columns.csv:3: expected 7 columns (t, Fx, Fy, Fz, Mx, My, Mz), found 6"),
              std::string::npos);
    write("number.csv", header + "0,0,0,0,0,0,0\n1,1,1,x,1,1,1\n2,1,1,1,1,1,nan\n");
    EXPECT_NE(errorOf(R"({"type": "timeSeries", "file": "number.csv"})")
                  .find("number.csv:3: column 4 (Fz): expected a finite number, found \"x\""),
              std::string::npos);
    write("noHeader.csv", "0,0,0,0,0,0,0\n1,1,1,1,1,1,1\n");
    EXPECT_NE(errorOf(R"({"type": "timeSeries", "file": "noHeader.csv"})")
                  .find("noHeader.csv:1: expected a header line t, Fx, Fy, Fz, Mx, My, Mz (in this order), found \"0\" "
                        "in column 1 where t belongs"),
              std::string::npos);
    write("swapped.csv", "t,Mx,My,Mz,Fx,Fy,Fz\n0,0,0,0,0,0,0\n");
    EXPECT_NE(errorOf(R"({"type": "timeSeries", "file": "swapped.csv"})").find("found \"Mx\" in column 2 where Fx belongs"),
              std::string::npos);
    write("empty.csv", header);
    EXPECT_NE(errorOf(R"({"type": "timeSeries", "file": "empty.csv"})").find("empty.csv: no rows after the header"),
              std::string::npos);
    write("headerColumns.csv", "t,Fx,Fy,Fz\n0,0,0,0\n");
    EXPECT_NE(errorOf(R"({"type": "timeSeries", "file": "headerColumns.csv"})").find("headerColumns.csv:1: expected 7 columns"),
              std::string::npos);
}

}  // namespace
}  // namespace numels::body
