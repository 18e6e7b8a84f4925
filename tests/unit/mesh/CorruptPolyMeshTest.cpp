// Corrupt polyMesh input is rejected fast, naming the file, the line (or the
// entry) and the value, before anything is sized from a bad count or label:
// one out-of-range owner label used to size the mesh for a billion cells.
#include "MeshTestSupport.hpp"

#include "FoamFile.hpp"
#include "OpenFoamMesh.hpp"

#include <gmock/gmock.h>

#include <chrono>

namespace numels::mesh::test {
namespace {

using testing::HasSubstr;

// The error of reading `dir`, which must come within a second.
std::string readError(const std::filesystem::path& dir) {
    const auto start = std::chrono::steady_clock::now();
    const std::string message = inputErrorOf([&] { OpenFoamMesh::read(dir); });
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
    EXPECT_FALSE(message.empty());
    return message;
}

TEST(CorruptPolyMesh, OutOfRangeOwnerLabelNamesFileLineAndValue) {
    TempDir tmp;
    const auto dir = copyPolyMesh("damBreak", tmp.path());
    edit(dir / "owner", "(\n0\n0\n1\n", "(\n0\n999999999\n1\n");
    const std::string where = (dir / "owner").string() + ":" + std::to_string(lineOf(dir / "owner", "999999999"));
    EXPECT_THAT(readError(dir), HasSubstr(where + ": entry 1 of owner is 999999999, out of range; the largest cell "
                                                  "label is 2267 (the owner header's note says nCells:2268"));
}

TEST(CorruptPolyMesh, OutOfRangeNeighbourLabelWithoutNoteIsBoundedByTheFaces) {
    TempDir tmp;
    const auto dir = copyPolyMesh("damBreak", tmp.path());
    edit(dir / "owner", "note        \"nPoints:4746  nCells:2268  nFaces:9176  nInternalFaces:4432\";", "");
    edit(dir / "neighbour", "(\n1\n23\n", "(\n1\n999999999\n");
    const std::string where =
        (dir / "neighbour").string() + ":" + std::to_string(lineOf(dir / "neighbour", "999999999"));
    EXPECT_THAT(readError(dir), HasSubstr(where + ": entry 1 of neighbour is 999999999, out of range; the largest "
                                                  "cell label is 4587 (faces holds 9176 faces"));
}

TEST(CorruptPolyMesh, CellLabelPastTheLastCellLeavesCellsWithoutFaces) {
    TempDir tmp;
    const auto dir = copyPolyMesh("damBreak", tmp.path());
    edit(dir / "owner", "note        \"nPoints:4746  nCells:2268  nFaces:9176  nInternalFaces:4432\";", "");
    edit(dir / "owner", "(\n0\n0\n1\n", "(\n0\n2300\n1\n");
    EXPECT_THAT(readError(dir), HasSubstr("cell 2268 has 0 faces in owner and neighbour (the largest cell label is "
                                          "2300); every cell needs at least 4"));
}

TEST(CorruptPolyMesh, NegativeLabelIsAnError) {
    TempDir tmp;
    const auto dir = copyPolyMesh("damBreak", tmp.path());
    edit(dir / "neighbour", "(\n1\n23\n", "(\n1\n-23\n");
    EXPECT_THAT(readError(dir), HasSubstr("entry 1 of neighbour is -23, a negative cell label"));
}

TEST(CorruptPolyMesh, CountLargerThanTheFileCanHoldIsAnError) {
    TempDir tmp;
    const auto dir = copyPolyMesh("damBreak", tmp.path());
    edit(dir / "points", "4746\n(", "999999999\n(");
    EXPECT_THAT(readError(dir), HasSubstr("points claims 999999999 entries, but the "));
    edit(dir / "points", "999999999\n(", "4746\n(");
    edit(dir / "faces", "4(1 25 241 217)", "999999999(1 25 241 217)");
    EXPECT_THAT(readError(dir), HasSubstr("face 0 of 9176 claims 999999999 entries"));
    edit(dir / "faces", "999999999(1 25 241 217)", "4(1 25 241 217)");
    edit(dir / "owner", "9176\n(", "9177\n(");
    EXPECT_THAT(readError(dir), HasSubstr("owner holds 9177 entries, but faces holds 9176 faces"));
}

TEST(CorruptPolyMesh, NonFinitePointIsAnError) {
    TempDir tmp;
    const auto dir = copyPolyMesh("damBreak", tmp.path());
    edit(dir / "points", "(0.01269565217 0 0)", "(0.01269565217 nan 0)");
    const std::string where = (dir / "points").string() + ":" + std::to_string(lineOf(dir / "points", "nan"));
    EXPECT_THAT(readError(dir), HasSubstr(where + ": entry 1 of points has component 1 = nan; expected a finite"));
}

TEST(CorruptPolyMesh, PatchLargerThanTheFacesLeftIsAnError) {
    TempDir tmp;
    const auto dir = copyPolyMesh("smallPolyMesh", tmp.path());
    edit(dir / "boundary", "nFaces          6;", "nFaces          2000000000;");
    EXPECT_THAT(readError(dir), HasSubstr("patch \"sides\" has 2000000000 faces, but only 6 faces are left"));
}

TEST(CorruptPolyMesh, FaceOffsetPastTheLabelsIsAnError) {
    TempDir tmp;
    const auto dir = copyPolyMesh("smallPolyMesh", tmp.path());
    writeText(dir / "faces", "FoamFile { format ascii; class faceCompactList; }\n3(0 100 4)\n4(0 1 2 3)\n");
    EXPECT_THAT(readError(dir), HasSubstr("face 0 runs from offset 0 to 100"));
}

TEST(CorruptPolyMesh, UniformListCannotClaimMoreThanItsBound) {
    TempDir tmp;
    const auto dir = copyPolyMesh("smallPolyMesh", tmp.path());
    writeText(dir / "owner", "FoamFile { format ascii; class labelList; }\n2000000000{0}\n");
    EXPECT_THAT(readError(dir), HasSubstr("owner holds 2000000000 entries, but faces holds 15 faces"));
    writeText(dir / "points", "FoamFile { format ascii; class vectorField; }\n2000000000{(0 0 0)}\n");
    EXPECT_THAT(readError(dir), HasSubstr("the uniform list points claims 2000000000 entries"));
}

TEST(CorruptPolyMesh, CaseFolderGivenForThePolyMeshFolderGetsAHint) {
    const std::string message = inputErrorOf([] {
        const Dict root = Dict::parse(R"({"mesh": {"type": "openfoam", "path": "damBreak/"}})", "case.json");
        registry::Registry<MeshSource>::instance().create({fixture("")}, root.sub("mesh"));
    });
    EXPECT_THAT(message, HasSubstr("case.json: mesh.path: \"damBreak/\" is not a polyMesh folder (no faces file in "
                                   "it), but it holds constant/polyMesh: did you mean "
                                   "\"damBreak/constant/polyMesh\"?"));
    const std::string constant = inputErrorOf([] {
        const Dict root = Dict::parse(R"({"mesh": {"type": "openfoam", "path": "damBreak/constant"}})", "case.json");
        registry::Registry<MeshSource>::instance().create({fixture("")}, root.sub("mesh"));
    });
    EXPECT_THAT(constant, HasSubstr("did you mean \"damBreak/constant/polyMesh\"?"));
}

}  // namespace
}  // namespace numels::mesh::test
