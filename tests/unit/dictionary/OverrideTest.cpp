// `--set KEY=VALUE`: the key grammar, JSON values with hints, and errors in
// overridden values that name the override rather than case.json.
#include "DictTestSupport.hpp"
#include "dictionary/Dict.hpp"
#include "dictionary/Override.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>

namespace numels {
namespace {

using testing::HasSubstr;
using testing::StartsWith;

using test::errorOf;

TEST(Override, MalformedKeysAreRejectedQuotingTheArgument) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"time..endTime=1", "two dots"},
        {"mesh.blocks[0]cells=[4,4,1]", "expected \".\" or \"[\" after [0]"},
        {"=1", "the key is empty"},
        {"time.=1", "ends with a dot"},
        {".time=1", "starts with a dot"},
        {"mesh.blocks[x].cells=1", "expected an index (digits) in [], found [x]"},
        {"mesh.blocks[].cells=1", "found []"},
        {"mesh.blocks[0.cells=1", "without a closing \"]\""},
        {"mesh.blocks0].cells=1", "without an opening \"[\""},
        {"mesh.blocks.[0]=1", "right after a dot"},
        {"time.endTime =1", "blank"},
    };
    for (const auto& [arg, why] : cases) {
        SCOPED_TRACE(arg);
        Dict d = test::sampleCase();
        const std::string msg = errorOf([&] { d.applyOverride(arg); });
        EXPECT_THAT(msg, StartsWith("--set " + arg + ": malformed KEY"));
        EXPECT_THAT(msg, HasSubstr(why));
        EXPECT_EQ(d.json(), test::sampleCase().json());  // nothing applied
    }
}

TEST(Override, NumbersJsonRejectsGetTheirJsonSpelling) {
    Dict d = test::sampleCase();
    EXPECT_THAT(errorOf([&] { d.applyOverride("time.deltaT=.5"); }),
                HasSubstr("--set time.deltaT=.5: VALUE .5 is not a JSON number; write 0.5"));
    EXPECT_THAT(errorOf([&] { d.applyOverride("time.deltaT=-.5"); }), HasSubstr("write -0.5"));
    EXPECT_THAT(errorOf([&] { d.applyOverride("time.deltaT=+2"); }), HasSubstr("write 2"));
    EXPECT_THAT(errorOf([&] { d.applyOverride("time.deltaT=1."); }), HasSubstr("write 1.0"));
    EXPECT_THAT(errorOf([&] { d.applyOverride("time.deltaT=.5e-3"); }), HasSubstr("write 0.5e-3"));
    EXPECT_EQ(dictionary::jsonNumberSpelling("0.5"), "");
    EXPECT_EQ(dictionary::jsonNumberSpelling("CICSAM"), "");
    EXPECT_EQ(dictionary::jsonNumberSpelling("."), "");
}

TEST(Override, EmptyOrBrokenValueIsAnError) {
    Dict d = test::sampleCase();
    EXPECT_THAT(errorOf([&] { d.applyOverride("time.endTime="); }), HasSubstr("--set time.endTime=: VALUE is empty"));
    EXPECT_THAT(errorOf([&] { d.applyOverride("time.endTime=1e999"); }),
                HasSubstr("--set time.endTime=1e999: VALUE holds a number out of range: 1e999"));
    EXPECT_THAT(errorOf([&] { d.applyOverride("mesh.blocks.0.cells=[4,4"); }),
                HasSubstr("--set mesh.blocks.0.cells=[4,4: VALUE is not valid JSON"));
}

TEST(Override, ValidKeysStillWork) {
    Dict d = test::sampleCase();
    d.applyOverride("mesh.blocks.0.cells=[8,8,1]");
    d.applyOverride("mesh.blocks[0].max[2]=0.2");
    d.applyOverride("mesh.type=openfoam");
    d.applyOverride("time.deltaT=0.5");
    EXPECT_EQ(d.sub("mesh").list("blocks").at(0).get<std::vector<int>>("cells"), (std::vector<int>{8, 8, 1}));
    EXPECT_DOUBLE_EQ(d.sub("mesh").list("blocks").at(0).get<std::vector<double>>("max")[2], 0.2);
    EXPECT_EQ(d.sub("mesh").get<std::string>("type"), "openfoam");
    EXPECT_DOUBLE_EQ(d.sub("time").get<double>("deltaT"), 0.5);
}

TEST(Override, IndexIntoAnObjectOrHugeIndexIsAnError) {
    Dict d = test::sampleCase();
    EXPECT_THAT(errorOf([&] { d.applyOverride("time[0]=1"); }), HasSubstr("time is an object, not an array"));
    EXPECT_THAT(errorOf([&] { d.applyOverride("mesh.blocks.99999999999999999999999.cells=1"); }),
                HasSubstr("expected an index"));
}

TEST(Override, ErrorInAnOverriddenValueNamesTheOverride) {
    Dict d = test::sampleCase();
    d.applyOverride("time.endTime=\"soon\"");
    const std::string msg = errorOf([&] { d.sub("time").get<double>("endTime"); });
    EXPECT_THAT(msg, StartsWith("--set time.endTime=\"soon\": time.endTime: expected a number"));
    // A key the file gave is still located in the file.
    d.applyOverride("time.deltaT=true");
    d.applyOverride("time.deltaT=0.1");
    EXPECT_THAT(errorOf([&] { d.sub("mesh").get<double>("type"); }), StartsWith("case.json: mesh.type"));
}

TEST(Override, ErrorBelowAnOverriddenObjectNamesTheOverride) {
    Dict d = test::sampleCase();
    d.applyOverride("mesh.blocks[0]={\"min\":[0,0,0],\"cells\":\"many\"}");
    const Dict block = d.sub("mesh").list("blocks").at(0);
    EXPECT_THAT(errorOf([&] { block.get<std::vector<int>>("cells"); }),
                StartsWith("--set mesh.blocks[0]={\"min\":[0,0,0],\"cells\":\"many\"}: mesh.blocks[0].cells"));
}

TEST(Override, UnknownKeyAddedByAnOverrideNamesTheOverride) {
    ParamSpec spec;
    spec.required("endTime", ParamType::number, "s", "end").optional("deltaT", ParamType::number, 0.1, "s", "step");
    Dict d = test::sampleCase();
    d.applyOverride("time.endTme=1");
    EXPECT_THAT(errorOf([&] { d.sub("time").validated(spec, "time"); }),
                StartsWith("--set time.endTme=1: time: unknown key \"endTme\" for time"));
}

TEST(Override, IntegerTooLargeForIntIsAnError) {
    Dict d = test::sampleCase();
    d.applyOverride("mesh.blocks.0.cells=[5000000000,1,1]");
    EXPECT_THAT(errorOf([&] { d.sub("mesh").list("blocks").at(0).get<std::array<int, 3>>("cells"); }),
                HasSubstr("expected 3 integers [nx, ny, nz], found [5000000000,1,1]"));
    d.applyOverride("time.n=3000000000");
    EXPECT_THAT(errorOf([&] { d.sub("time").get<int>("n"); }), HasSubstr("expected an integer of at most"));
}

}  // namespace
}  // namespace numels
