// Bad body input is an input error at its key: inertia that no body has, a
// misspelt or repeated degree of freedom.
#include "InputError.hpp"
#include "body/Dof.hpp"
#include "body/MassProperties.hpp"

#include <gtest/gtest.h>

namespace numels::body {
namespace {

std::string inputError(const std::string& json) {
    try {
        const Dict body = Dict::parse(json, "case.json");
        MassProperties::read(body);
        if (body.has("dof")) DofMask::parse(body, "dof");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(BodyInput, InertiaMustBeSymmetricPositiveDefiniteAndPhysical) {
    EXPECT_NE(inputError(R"({"mass": 1, "inertia": [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]})").find("not symmetric"),
              std::string::npos);
    EXPECT_NE(inputError(R"({"mass": 1, "inertia": [[1, 0, 0], [0, -2, 0], [0, 0, 1]]})")
                  .find("expected a symmetric positive definite 3x3 matrix [kg m2]"),
              std::string::npos);
    EXPECT_NE(inputError(R"({"mass": 1, "inertia": [[1, 0, 0], [0, 1, 0], [0, 0, 5]]})").find("triangle inequality"),
              std::string::npos);
    EXPECT_NE(inputError(R"({"mass": 0, "inertia": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]})").find("mass > 0"),
              std::string::npos);
    EXPECT_EQ(inputError(R"({"mass": 241, "inertia": [[10, 0, 1], [0, 20, 0], [1, 0, 25]]})"), "");
}

TEST(BodyInput, MisspeltOrRepeatedDofIsNamed) {
    const std::string ok = R"("mass": 1, "inertia": [[1, 0, 0], [0, 1, 0], [0, 0, 1]])";
    EXPECT_NE(inputError("{" + ok + R"(, "dof": ["heave", "pich"]})").find("did you mean \"pitch\""), std::string::npos);
    EXPECT_NE(inputError("{" + ok + R"(, "dof": ["heave", "heave"]})").find("listed twice"), std::string::npos);
    const Dict d = Dict::parse("{" + ok + R"(, "dof": ["surge", "pitch"]})", "case.json");
    const auto m = DofMask::parse(d, "dof");
    EXPECT_TRUE(m.free(Dof::surge));
    EXPECT_TRUE(m.free(Dof::pitch));
    EXPECT_EQ(m.count(), 2);
}

}  // namespace
}  // namespace numels::body
