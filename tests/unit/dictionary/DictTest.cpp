#include "DictTestSupport.hpp"
#include "dictionary/Dict.hpp"

#include "Types.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace numels {
namespace {

using testing::HasSubstr;

using test::errorOf;

TEST(Dict, ReadsTypedValuesByKeyPath) {
    const Dict d = test::sampleCase();
    EXPECT_DOUBLE_EQ(d.sub("time").get<double>("endTime"), 2.0);
    const Dict block = d.sub("mesh").list("blocks").at(0);
    EXPECT_EQ(block.path(), "mesh.blocks[0]");
    EXPECT_EQ((block.get<std::array<int, 3>>("cells")), (std::array<int, 3>{4, 4, 1}));
    EXPECT_TRUE(block.get<Vec3>("max").isApprox(Vec3(1, 1, 0.1)));
}

TEST(Dict, WrongTypeNamesPathExpectedAndFound) {
    const Dict d = Dict::parse(R"({"time": {"endTime": "long"}})", "case.json");
    const std::string msg = errorOf([&] { d.sub("time").get<double>("endTime"); });
    EXPECT_THAT(msg, HasSubstr("case.json: time.endTime"));
    EXPECT_THAT(msg, HasSubstr("expected a number"));
    EXPECT_THAT(msg, HasSubstr("\"long\""));
}

TEST(Dict, MissingRequiredKeySaysSo) {
    const std::string msg = errorOf([&] { test::sampleCase().sub("time").get<double>("writeInterval"); });
    EXPECT_THAT(msg, HasSubstr("time: missing required key \"writeInterval\""));
}

TEST(Dict, SyntaxErrorGivesFileLineAndColumn) {
    const std::string msg = errorOf([] { Dict::parse("{\n  \"a\": 1,\n  \"b\" 2\n}", "cases/x/case.json"); });
    EXPECT_THAT(msg, HasSubstr("cases/x/case.json:3:"));
    EXPECT_THAT(msg, HasSubstr("JSON syntax error"));
}

TEST(Dict, CommentsAreAllowed) {
    const Dict d = Dict::parse("// a case\n{\n  /* the end */ \"endTime\": 2, // s\n  \"n\": 1\n}\n", "case.json");
    EXPECT_DOUBLE_EQ(d.get<double>("endTime"), 2.0);
    EXPECT_EQ(d.get<int>("n"), 1);
}

TEST(Dict, SyntaxErrorAfterCommentsKeepsLineAndColumn) {
    const std::string msg =
        errorOf([] { Dict::parse("{\n  // one\n  /* two\n  three */\n  \"a\": 1\n  \"b\": 2\n}", "case.json"); });
    EXPECT_THAT(msg, HasSubstr("case.json:6:5: JSON syntax error"));
    EXPECT_THAT(errorOf([] { Dict::parse("{\"a\": 1 /* open", "case.json"); }), HasSubstr("case.json:1:"));
}

TEST(Dict, NumberOutOfRangeIsAnInputErrorWithItsPlace) {
    const std::string msg = errorOf([] { Dict::parse("{\n  \"a\": 1,\n  \"b\": 1e999\n}", "case.json"); });
    EXPECT_THAT(msg, HasSubstr("case.json:3:8: JSON number out of range: 1e999"));
}

TEST(Dict, MissingFileIsAnInputError) {
    const std::string msg = errorOf([] { Dict::readFile("/nonexistent/case.json"); });
    EXPECT_THAT(msg, HasSubstr("/nonexistent/case.json: cannot open"));
}

TEST(Dict, OverrideSetsNestedArrayEntry) {
    Dict d = test::sampleCase();
    d.applyOverride("mesh.blocks.0.cells=[8,8,1]");
    EXPECT_EQ((d.sub("mesh").list("blocks").at(0).get<std::array<int, 3>>("cells")), (std::array<int, 3>{8, 8, 1}));
    d.applyOverride("mesh.blocks[0].cells[1]=16");
    EXPECT_EQ(d.sub("mesh").list("blocks").at(0).get<std::vector<int>>("cells")[1], 16);
}

TEST(Dict, OverrideTakesBareWordAsString) {
    Dict d = test::sampleCase();
    d.applyOverride("schemes.convection.alpha=HRIC");
    EXPECT_EQ(d.sub("schemes").sub("convection").get<std::string>("alpha"), "HRIC");
}

TEST(Dict, OverrideOfMissingParentSuggestsKey) {
    Dict d = test::sampleCase();
    const std::string msg = errorOf([&] { d.applyOverride("tiem.endTime=3"); });
    EXPECT_THAT(msg, HasSubstr("no key \"tiem\""));
    EXPECT_THAT(msg, HasSubstr("did you mean \"time\""));
    EXPECT_THAT(errorOf([&] { d.applyOverride("mesh.blocks.3.cells=[1,1,1]"); }), HasSubstr("out of range"));
    EXPECT_THAT(errorOf([&] { d.applyOverride("noequals"); }), HasSubstr("expected KEY=VALUE"));
}

TEST(Dict, ValidatedRejectsUnknownKeyWithSuggestion) {
    ParamSpec spec;
    spec.required("endTime", ParamType::number, "s", "end").optional("deltaT", ParamType::number, 0.1, "s", "step");
    const Dict d = Dict::parse(R"({"endTime": 1, "deltaTT": 0.2})", "case.json");
    const std::string msg = errorOf([&] { d.validated(spec, "time"); });
    EXPECT_THAT(msg, HasSubstr("unknown key \"deltaTT\" for time"));
    EXPECT_THAT(msg, HasSubstr("did you mean \"deltaT\""));
}

TEST(Dict, ValidatedFillsAndNotesDefaults) {
    ParamSpec spec;
    spec.required("endTime", ParamType::number, "s", "end").optional("deltaT", ParamType::number, 0.1, "s", "step");
    const Dict d = Dict::parse(R"({"time": {"endTime": 1}})", "case.json").sub("time").validated(spec, "time");
    EXPECT_DOUBLE_EQ(d.get<double>("deltaT"), 0.1);
    ASSERT_FALSE(d.notes().lines.empty());
    EXPECT_THAT(d.notes().lines.back(), HasSubstr("time.deltaT = 0.1 (default)"));
}

TEST(Dict, ValidatedChecksTypesAndChoices) {
    ParamSpec spec;
    spec.choice("time", {"Euler", "CrankNicolson"}, "Euler", "scheme").optional("n", ParamType::integer, 1, "", "n");
    EXPECT_THAT(errorOf([&] { Dict::parse(R"({"time": "crankNicolson"})", "c").validated(spec, "schemes"); }),
                HasSubstr("did you mean \"CrankNicolson\"? (names are case-sensitive)"));
    EXPECT_THAT(errorOf([&] { Dict::parse(R"({"n": 1.5})", "c").validated(spec, "schemes"); }),
                HasSubstr("expected integer"));
    EXPECT_THAT(errorOf([&] { Dict::parse(R"({})", "c").validated(ParamSpec().required("x", ParamType::vector, "m", "a point"), "thing"); }),
                HasSubstr("missing required key \"x\""));
}

}  // namespace
}  // namespace numels
