// The `openfoam` mesh source: the hand-made fixture, OpenFOAM's damBreak mesh,
// compact and binary faces, and the reader's errors.
#include "MeshTestSupport.hpp"

#include "OpenFoamMesh.hpp"
#include "mesh/MeshQuality.hpp"

#include <algorithm>
#include <tuple>

namespace numels::mesh::test {
namespace {

void expectSmallPolyMesh(const PolyMesh& mesh) {
    // A unit cube (cell 0), a prism on the triangle (1,0) (2,0) (1,1) of height 1 (cell 1),
    // and on top of both a 7-faced polyhedron of height 1 sheared by 0.3 in x (cell 2).
    EXPECT_EQ(mesh.nPoints(), 14);
    EXPECT_EQ(mesh.nFaces(), 15);
    EXPECT_EQ(mesh.nInternalFaces(), 3);
    ASSERT_EQ(mesh.nCells(), 3);
    EXPECT_EQ(mesh.cellFaces()[0].size(), 6u);
    EXPECT_EQ(mesh.cellFaces()[1].size(), 5u);
    EXPECT_EQ(mesh.cellFaces()[2].size(), 7u);
    const auto& g = mesh.geometry();
    // Volumes: 1; 1/2 * 1; (base 1 + 1/2) * height 1 (a shear keeps the volume).
    EXPECT_NEAR(g.V[0], 1.0, 1e-14);
    EXPECT_NEAR(g.V[1], 0.5, 1e-14);
    EXPECT_NEAR(g.V[2], 1.5, 1e-14);
    // Centres: (1/2, 1/2, 1/2); the triangle's centroid (4/3, 1/3) at z = 1/2; the base's
    // centroid ((1/2 * 1 + 4/3 * 1/2) / 1.5, (1/2 * 1 + 1/3 * 1/2) / 1.5) = (7/9, 4/9),
    // moved by half the shear, at z = 3/2.
    EXPECT_LT((g.C[0] - Vec3(0.5, 0.5, 0.5)).norm(), 1e-14);
    EXPECT_LT((g.C[1] - Vec3(4.0 / 3.0, 1.0 / 3.0, 0.5)).norm(), 1e-14);
    EXPECT_LT((g.C[2] - Vec3(7.0 / 9.0 + 0.15, 4.0 / 9.0, 1.5)).norm(), 1e-14);
    ASSERT_EQ(mesh.patches().size(), 4u);
    const std::vector<std::tuple<std::string, PatchType, Index, Index>> patches{
        {"bottom", PatchType::wall, 3, 2},
        {"top", PatchType::patch, 5, 1},
        {"front", PatchType::symmetry, 6, 3},
        {"sides", PatchType::wall, 9, 6}};
    for (std::size_t p = 0; p < patches.size(); ++p) {
        EXPECT_EQ(mesh.patches()[p].name, std::get<0>(patches[p]));
        EXPECT_EQ(mesh.patches()[p].type, std::get<1>(patches[p]));
        EXPECT_EQ(mesh.patches()[p].start, std::get<2>(patches[p]));
        EXPECT_EQ(mesh.patches()[p].size, std::get<3>(patches[p]));
    }
}

TEST(OpenFoamMesh, ReadsTheHandMadeMeshWithHexPrismAndPolyhedron) {
    expectSmallPolyMesh(*meshFromJson(R"({"type": "openfoam"})", fixture("smallPolyMesh")));
}

TEST(OpenFoamMesh, ReadsFaceCompactListAsTheSameMesh) {
    TempDir tmp;
    const auto dir = copyPolyMesh("smallPolyMesh", tmp.path());
    const auto ascii = OpenFoamMesh::read(dir);
    std::string compact = "FoamFile { version 2.0; format ascii; class faceCompactList; object faces; }\n";
    compact += std::to_string(ascii->nFaces() + 1) + "\n(";
    for (Index o : ascii->faces().offsets()) compact.append(" ").append(std::to_string(o));
    compact += ")\n" + std::to_string(ascii->faces().items().size()) + "\n(";
    for (Index p : ascii->faces().items()) compact.append(" ").append(std::to_string(p));
    writeText(dir / "faces", compact + ")\n");
    expectSmallPolyMesh(*OpenFoamMesh::read(dir));
}

TEST(OpenFoamMesh, ReadsBinaryFilesAsTheSameMesh) {
    // Written by OpenFOAM's foamFormatConvert from smallPolyMesh (see its README.md).
    const auto binary = OpenFoamMesh::read(fixture("smallPolyMeshBinary/constant/polyMesh"));
    expectSmallPolyMesh(*binary);
    const auto ascii = OpenFoamMesh::read(fixture("smallPolyMesh/constant/polyMesh"));
    EXPECT_EQ(binary->points(), ascii->points());
    EXPECT_EQ(binary->faces().items(), ascii->faces().items());
}

TEST(OpenFoamMesh, DamBreakMatchesCheckMeshCounts) {
    // checkMesh (OpenFOAM v1912) on tests/fixtures/mesh/damBreak; see its README.md.
    const auto mesh = meshFromJson(R"({"type": "openfoam", "path": "constant/polyMesh"})", fixture("damBreak"));
    EXPECT_EQ(mesh->nPoints(), 4746);
    EXPECT_EQ(mesh->nFaces(), 9176);
    EXPECT_EQ(mesh->nInternalFaces(), 4432);
    EXPECT_EQ(mesh->nCells(), 2268);
    const std::vector<std::tuple<std::string, PatchType, Index>> patches{{"leftWall", PatchType::wall, 50},
                                                                         {"rightWall", PatchType::wall, 50},
                                                                         {"lowerWall", PatchType::wall, 62},
                                                                         {"atmosphere", PatchType::patch, 46},
                                                                         {"defaultFaces", PatchType::empty, 4536}};
    ASSERT_EQ(mesh->patches().size(), patches.size());
    for (std::size_t p = 0; p < patches.size(); ++p) {
        EXPECT_EQ(mesh->patches()[p].name, std::get<0>(patches[p]));
        EXPECT_EQ(mesh->patches()[p].type, std::get<1>(patches[p]));
        EXPECT_EQ(mesh->patches()[p].size, std::get<2>(patches[p]));
    }
    const auto report = checkQuality(*mesh);
    EXPECT_NEAR(report.totalVolume, 0.004962599128824138, 1e-12 * 0.004962599128824138);
    EXPECT_TRUE(report.errors.empty());
}

TEST(OpenFoamMesh, MissingFolderIsAnErrorAtConstruction) {
    const std::string message = inputErrorOf([] {
        const Dict root = Dict::parse(R"({"mesh": {"type": "openfoam", "path": "nowhere"}})", "case.json");
        registry::Registry<MeshSource>::instance().create({fixture("smallPolyMesh")}, root.sub("mesh"));
    });
    EXPECT_NE(message.find("case.json: mesh.path: no OpenFOAM mesh folder"), std::string::npos) << message;
}

TEST(OpenFoamMesh, MissingFileIsAnErrorNamingIt) {
    TempDir tmp;
    const auto dir = copyPolyMesh("smallPolyMesh", tmp.path());
    std::filesystem::remove(dir / "owner");
    const std::string message = inputErrorOf([&] { OpenFoamMesh::read(dir); });
    EXPECT_NE(message.find((dir / "owner").string() + ": cannot open file"), std::string::npos) << message;
}

TEST(OpenFoamMesh, CompressedFileIsAnErrorSayingSo) {
    TempDir tmp;
    const auto dir = copyPolyMesh("smallPolyMesh", tmp.path());
    std::filesystem::rename(dir / "points", dir / "points.gz");
    const std::string message = inputErrorOf([&] { OpenFoamMesh::read(dir); });
    EXPECT_NE(message.find("points.gz: gzip-compressed mesh files are not read"), std::string::npos) << message;
}

TEST(OpenFoamMesh, MalformedFaceIsAnErrorNamingFileAndLine) {
    TempDir tmp;
    const auto dir = copyPolyMesh("smallPolyMesh", tmp.path());
    edit(dir / "faces", "4(0 5 9 4)", "4(0 5 9)");
    const std::string message = inputErrorOf([&] { OpenFoamMesh::read(dir); });
    const std::string where = (dir / "faces").string() + ":" + std::to_string(lineOf(dir / "faces", "4(0 5 9)"));
    EXPECT_NE(message.find(where + ": face 9 of 15: expected a point label, found \")\""), std::string::npos)
        << message;
}

TEST(OpenFoamMesh, MalformedPointIsAnErrorNamingFileAndLine) {
    TempDir tmp;
    const auto dir = copyPolyMesh("smallPolyMesh", tmp.path());
    edit(dir / "points", "(1 1 1)", "(1 1 x)");
    const std::string message = inputErrorOf([&] { OpenFoamMesh::read(dir); });
    const std::string where = (dir / "points").string() + ":" + std::to_string(lineOf(dir / "points", "(1 1 x)"));
    EXPECT_NE(message.find(where + ": expected a number (entry 8 of points), found \"x\""), std::string::npos)
        << message;
}

TEST(OpenFoamMesh, ListSizeMismatchIsAnError) {
    TempDir tmp;
    const auto dir = copyPolyMesh("smallPolyMesh", tmp.path());
    edit(dir / "neighbour", "3\n(", "2\n(");
    const std::string message = inputErrorOf([&] { OpenFoamMesh::read(dir); });
    EXPECT_NE(message.find("neighbour:"), std::string::npos) << message;
    EXPECT_NE(message.find("expected \")\" after the 2 entries of neighbour"), std::string::npos) << message;
}

TEST(OpenFoamMesh, UnsupportedPatchTypeIsAnErrorNamingPatchAndType) {
    TempDir tmp;
    const auto dir = copyPolyMesh("smallPolyMesh", tmp.path());
    edit(dir / "boundary", "symmetryPlane;", "cyclicAMI;");
    const std::string message = inputErrorOf([&] { OpenFoamMesh::read(dir); });
    const std::string where = (dir / "boundary").string() + ":" + std::to_string(lineOf(dir / "boundary", "front"));
    EXPECT_NE(message.find(where + ": patch \"front\" has type \"cyclicAMI\", which numels does not support"),
              std::string::npos)
        << message;
}

TEST(OpenFoamMesh, CyclicPatchesAreJoinedAsMeshCyclicWouldJoinThem) {
    // blockMesh's 4 x 3 x 1 channel with cyclic left/right (fixtures/mesh/README.md).
    const auto ours = OpenFoamMesh::read(fixture("cyclicChannel/constant/polyMesh"));
    EXPECT_EQ(ours->nCells(), 12);
    EXPECT_EQ(ours->nInternalFaces(), 17 + 3);
    ASSERT_EQ(ours->cyclic().pairs.size(), 1u);
    EXPECT_EQ(ours->cyclic().pairs[0].first, "left");
    EXPECT_EQ(ours->cyclic().pairs[0].second, "right");
    EXPECT_LT((ours->cyclic().pairs[0].translation - Vec3(1, 0, 0)).norm(), 1e-14);
    EXPECT_EQ(ours->findPatch("left"), -1);
    for (Index k : ours->cyclic().faces) {
        EXPECT_NEAR(ours->geometry().d[k].norm(), 0.25, 1e-14);
        EXPECT_NEAR(ours->geometry().w[k], 0.5, 1e-14);
    }
}

TEST(OpenFoamMesh, CyclicWithoutItsPartnerIsAnError) {
    TempDir tmp;
    const auto dir = copyPolyMesh("cyclicChannel", tmp.path());
    edit(dir / "boundary", "neighbourPatch  left;", "neighbourPatch  bottom;");
    const std::string message = inputErrorOf([&] { OpenFoamMesh::read(dir); });
    EXPECT_NE(message.find("cyclic patch \"left\" names neighbourPatch \"right\", which is not a cyclic patch naming "
                           "\"left\" back"),
              std::string::npos)
        << message;
}

TEST(OpenFoamMesh, InconsistentBoundaryIsAnError) {
    TempDir tmp;
    const auto dir = copyPolyMesh("smallPolyMesh", tmp.path());
    edit(dir / "boundary", "startFace       5;", "startFace       4;");
    const std::string message = inputErrorOf([&] { OpenFoamMesh::read(dir); });
    EXPECT_NE(message.find("patch \"top\" starts at face 4, expected 5"), std::string::npos) << message;
    edit(dir / "boundary", "startFace       4;", "startFace       5;");
    edit(dir / "boundary", "nFaces          6;", "nFacs           6;");
    const std::string missing = inputErrorOf([&] { OpenFoamMesh::read(dir); });
    EXPECT_NE(missing.find("patch \"sides\" has no nFaces entry"), std::string::npos) << missing;
}

TEST(OpenFoamMesh, OwnerCountMismatchAndBadPointLabelAreErrors) {
    TempDir tmp;
    const auto dir = copyPolyMesh("smallPolyMesh", tmp.path());
    edit(dir / "faces", "4(7 8 12 11)", "4(7 8 12 14)");
    const std::string label = inputErrorOf([&] { OpenFoamMesh::read(dir); });
    const std::string at = (dir / "faces").string() + ":" + std::to_string(lineOf(dir / "faces", "4(7 8 12 14)"));
    EXPECT_NE(label.find(at + ": entry 3 of face 14 of 15 is 14, out of range; the largest point label is 13 "
                              "(points holds 14 points)"),
              std::string::npos)
        << label;
    edit(dir / "faces", "4(7 8 12 14)", "4(7 8 12 11)");
    edit(dir / "owner", "15\n(\n0", "14\n(");
    const std::string owner = inputErrorOf([&] { OpenFoamMesh::read(dir); });
    const std::string where = (dir / "owner").string() + ":" + std::to_string(lineOf(dir / "owner", "14\n("));
    EXPECT_NE(owner.find(where + ": holds 14 owners, but faces holds 15 faces"), std::string::npos) << owner;
}

TEST(OpenFoamMesh, WrongClassIsAnError) {
    TempDir tmp;
    const auto dir = copyPolyMesh("smallPolyMesh", tmp.path());
    std::filesystem::copy_file(dir / "owner", dir / "points", std::filesystem::copy_options::overwrite_existing);
    const std::string message = inputErrorOf([&] { OpenFoamMesh::read(dir); });
    const std::string where = (dir / "points").string() + ":" + std::to_string(lineOf(dir / "points", "class"));
    EXPECT_NE(message.find(where + ": expected class vectorField, found class \"labelList\""), std::string::npos)
        << message;
}

}  // namespace
}  // namespace numels::mesh::test
