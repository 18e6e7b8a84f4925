#include "registry/Registrar.hpp"
#include "registry/RegistryImpl.hpp"

#include "DictTestSupport.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace numels {

// A family of its own for the tests, instantiated here as the core does for its families.
struct Shape {
    struct Context {
        double scale;
    };
    static constexpr std::string_view family = "testShape";
    static constexpr std::string_view familyDescription = "shapes for the registry tests";
    virtual ~Shape() = default;
    virtual double area() const = 0;
};

}  // namespace numels

template class numels::registry::Registry<numels::Shape>;

namespace numels {
namespace {

using testing::HasSubstr;

struct Square : Shape {
    Square(const Context& c, const Dict& d) : side(c.scale * d.get<double>("side")) {}
    static ParamSpec parameters() {
        ParamSpec s;
        s.optional("side", ParamType::number, 1.0, "m", "side length");
        return s;
    }
    double area() const override { return side * side; }
    double side;
};

struct Circle : Shape {
    Circle(const Context&, const Dict& d) : r(d.get<double>("radius")) {}
    static ParamSpec parameters() { return ParamSpec().required("radius", ParamType::number, "m", "radius"); }
    double area() const override { return 3.0 * r * r; }
    double r;
};

const registry::Registrar<Shape, Square> registerSquare{"square", "a square", Square::parameters()};
const registry::Registrar<Shape, Circle> registerCircle{"circle", "a circle", Circle::parameters()};

using test::errorOf;

using ShapeRegistry = registry::Registry<Shape>;

TEST(Registry, CreatesByPlainNameWithDefaults) {
    const auto s = ShapeRegistry::instance().create({2.0}, Dict::fromJson("square", "case.json", "shape"));
    EXPECT_DOUBLE_EQ(s->area(), 4.0);
}

TEST(Registry, CreatesFromObjectWithParameters) {
    const auto s = ShapeRegistry::instance().create({1.0}, Dict::parse(R"({"type": "square", "side": 3})", "case.json"));
    EXPECT_DOUBLE_EQ(s->area(), 9.0);
}

TEST(Registry, UnknownNameListsSortedNamesAndClosest) {
    const std::string msg = errorOf(
        [] { ShapeRegistry::instance().create({1.0}, Dict::fromJson("sqare", "case.json", "schemes.shape")); });
    EXPECT_THAT(msg, HasSubstr("case.json: schemes.shape: unknown testShape \"sqare\""));
    EXPECT_THAT(msg, HasSubstr("did you mean \"square\""));
    EXPECT_THAT(msg, HasSubstr("valid testShape names: circle, square"));
}

TEST(Registry, MisspeltParameterIsRejectedWithSuggestion) {
    const std::string msg = errorOf([] {
        ShapeRegistry::instance().create({1.0}, Dict::parse(R"({"type": "circle", "radus": 1})", "case.json"));
    });
    EXPECT_THAT(msg, HasSubstr("unknown key \"radus\" for circle"));
    EXPECT_THAT(msg, HasSubstr("did you mean \"radius\""));
}

TEST(Registry, MissingRequiredParameterIsRejected) {
    EXPECT_THAT(errorOf([] { ShapeRegistry::instance().create({1.0}, Dict::parse(R"({"type": "circle"})", "case.json")); }),
                HasSubstr("missing required key \"radius\""));
}

TEST(Registry, DuplicateNameIsJournalledAndFirstKept) {
    const std::size_t before = registry::Catalogue::instance().journal().size();
    const registry::Registrar<Shape, Circle> again{"square", "a second square", Circle::parameters()};
    const auto& journal = registry::Catalogue::instance().journal();
    ASSERT_EQ(journal.size(), before + 1);
    EXPECT_EQ(journal.back().duplicateOf, "(linked in)");
    const auto s = ShapeRegistry::instance().create({1.0}, Dict::fromJson("square", "case.json"));
    EXPECT_DOUBLE_EQ(s->area(), 1.0);
}

TEST(Registry, FamilyIsInTheCatalogue) {
    const auto& families = registry::Catalogue::instance().families();
    ASSERT_TRUE(families.count("testShape"));
    const auto entries = families.at("testShape").variants.at("")();
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[0].name, "circle");
}

}  // namespace
}  // namespace numels
