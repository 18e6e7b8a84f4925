#include "InputError.hpp"
#include "TempDir.hpp"
#include "TestMeshes.hpp"
#include "io/VtkWriter.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace numels::io::test {

namespace {

std::vector<std::filesystem::path> filesIn(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> out;
    for (const auto& e : std::filesystem::directory_iterator(dir)) out.push_back(e.path().filename());
    return out;
}

}  // namespace

TEST(VtkWriter, RejectsCellArrayOfWrongSize) {
    const TempDir dir;
    const auto s = hexahedra();
    const VtkWriter vtk(s.mesh);
    const std::vector<double> tooShort(7, 1.0);
    EXPECT_THROW(vtk.write(dir.path() / "a.vtu", {{"p", 1, tooShort}}, 0.0), InputError);
    EXPECT_THROW(vtk.write(dir.path() / "a.vtu", {{"U", 3, s.mesh.geometry().V}}, 0.0), InputError);
    EXPECT_TRUE(filesIn(dir.path()).empty());
}

TEST(VtkWriter, RejectsMovedPointsOfWrongCount) {
    const TempDir dir;
    const auto s = tetrahedra();
    const VtkWriter vtk(s.mesh);
    const std::vector<Vec3> moved(3, Vec3::Zero());
    EXPECT_THROW(vtk.write(dir.path() / "a.vtu", {}, 0.0, moved), InputError);
}

TEST(VtkWriter, MissingDirectoryIsARunError) {
    const TempDir dir;
    const auto s = tetrahedra();
    EXPECT_THROW(VtkWriter(s.mesh).write(dir.path() / "no" / "a.vtu", {}, 0.0), RunError);
}

TEST(VtkWriter, LeavesOnlyTheFinishedFile) {
    const TempDir dir;
    const auto s = wedges();
    const VtkWriter vtk(s.mesh);
    vtk.write(dir.path() / "a.vtu", {{"V", 1, s.mesh.geometry().V}}, 0.5);
    vtk.write(dir.path() / "a.vtu", {{"V", 1, s.mesh.geometry().V}}, 1.5);  // replaces it
    EXPECT_EQ(filesIn(dir.path()), std::vector<std::filesystem::path>{"a.vtu"});
}

TEST(VtkWriter, HeaderDeclaresRawAppendedLittleEndianUInt64) {
    const TempDir dir;
    const auto s = hexahedra();
    VtkWriter(s.mesh).write(dir.path() / "a.vtu", {{"V", 1, s.mesh.geometry().V}}, 0.0);
    const std::string text = readText(dir.path() / "a.vtu");
    for (const char* expected :
         {"type=\"UnstructuredGrid\"", "byte_order=\"LittleEndian\"", "header_type=\"UInt64\"",
          "<AppendedData encoding=\"raw\">", "NumberOfPoints=\"27\" NumberOfCells=\"8\"", "Name=\"TimeValue\""})
        EXPECT_NE(text.find(expected), std::string::npos) << expected;
    EXPECT_EQ(text.find("\"faces\""), std::string::npos);  // no polyhedra: no face stream
    EXPECT_EQ(text.substr(text.size() - 11), "</VTKFile>\n");
}

TEST(VtkWriter, EscapesArrayNames) {
    const TempDir dir;
    const auto s = tetrahedra();
    VtkWriter(s.mesh).write(dir.path() / "a.vtu", {{"a<b & \"c\"", 1, s.mesh.geometry().V}}, 0.0);
    EXPECT_NE(readText(dir.path() / "a.vtu").find("Name=\"a&lt;b &amp; &quot;c&quot;\""), std::string::npos);
}

TEST(VtkWriter, FileSizeIsHeaderPlusBlocks) {
    const TempDir dir;
    const auto s = polyhedra();
    const auto U = vectorArray(s.mesh.nCells());
    VtkWriter(s.mesh).write(dir.path() / "a.vtu", {{"V", 1, s.mesh.geometry().V}, {"U", 3, U}}, 0.0);
    const std::string text = readText(dir.path() / "a.vtu");
    const auto start = text.find("_", text.find("<AppendedData")) + 1;
    // Walk the blocks: each is a UInt64 byte count and that many bytes.
    // connectivity offsets types faces faceoffsets, TimeValue, Points, V, U
    std::size_t at = start;
    for (int block = 0; block < 9; ++block) {
        std::uint64_t bytes = 0;
        ASSERT_LE(at + sizeof bytes, text.size());
        text.copy(reinterpret_cast<char*>(&bytes), sizeof bytes, at);
        at += sizeof bytes + bytes;
    }
    ASSERT_LE(at, text.size());
    EXPECT_EQ(text.substr(at), "\n  </AppendedData>\n</VTKFile>\n");
}

}  // namespace numels::io::test
