#include "TempDir.hpp"
#include "io/PvdWriter.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace numels::io::test {

namespace {

using Entries = std::vector<std::pair<double, std::string>>;

}  // namespace

TEST(PvdWriter, ListsTimesInTheOrderAdded) {
    const TempDir dir;
    PvdWriter pvd(dir.path() / "case.pvd");
    pvd.add(0.0, "vtk/case_000000.vtu");
    pvd.add(0.1, "vtk/case_000001.vtu");
    pvd.add(1.0 / 3.0, "vtk/case_000002.vtu");
    const std::string text = readText(dir.path() / "case.pvd");
    const auto a = text.find("timestep=\"0\""), b = text.find("timestep=\"0.1\""),
               c = text.find("timestep=\"0.3333333333333333\"");
    ASSERT_NE(c, std::string::npos);
    EXPECT_LT(a, b);
    EXPECT_LT(b, c);
    EXPECT_NE(text.find("file=\"vtk/case_000002.vtu\""), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "case.pvd.tmp"));
}

TEST(PvdWriter, RestartKeepsTheEntriesBeforeItsTime) {
    const TempDir dir;
    {
        PvdWriter first(dir.path() / "case.pvd");
        for (int i = 0; i < 4; ++i) first.add(i * 0.5, "vtk/" + std::to_string(i) + ".vtu");
    }
    PvdWriter restart(dir.path() / "case.pvd");
    EXPECT_EQ(restart.entries().size(), 4u);
    restart.add(1.0, "vtk/2b.vtu");
    EXPECT_EQ(restart.entries(), (Entries{{0.0, "vtk/0.vtu"}, {0.5, "vtk/1.vtu"}, {1.0, "vtk/2b.vtu"}}));
    EXPECT_EQ(PvdWriter(dir.path() / "case.pvd").entries(), restart.entries());
}

TEST(PvdWriter, FreshRunFromZeroReplacesAnOldList) {
    const TempDir dir;
    PvdWriter(dir.path() / "case.pvd").add(2.0, "vtk/old.vtu");
    PvdWriter fresh(dir.path() / "case.pvd");
    fresh.add(0.0, "vtk/new.vtu");
    EXPECT_EQ(PvdWriter(dir.path() / "case.pvd").entries(), (Entries{{0.0, "vtk/new.vtu"}}));
}

TEST(PvdWriter, FileNamesRoundTripThroughEscaping) {
    const TempDir dir;
    PvdWriter(dir.path() / "case.pvd").add(0.25, "vtk/a&b <\"c\">.vtu");
    EXPECT_NE(readText(dir.path() / "case.pvd").find("file=\"vtk/a&amp;b &lt;&quot;c&quot;&gt;.vtu\""),
              std::string::npos);
    EXPECT_EQ(PvdWriter(dir.path() / "case.pvd").entries(), (Entries{{0.25, "vtk/a&b <\"c\">.vtu"}}));
}

}  // namespace numels::io::test
