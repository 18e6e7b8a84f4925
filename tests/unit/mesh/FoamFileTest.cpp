// The FoamFile reader: list forms, comments, headers, binary sizes, errors.
#include "MeshTestSupport.hpp"

#include "FoamFile.hpp"

#include <cstdint>
#include <cstring>

namespace numels::mesh::test {
namespace {

std::filesystem::path write(const TempDir& tmp, const std::string& name, const std::string& text) {
    writeText(tmp.path() / name, text);
    return tmp.path() / name;
}

template <class T> std::string raw(std::initializer_list<T> values) {
    std::string s;
    for (T v : values) s.append(reinterpret_cast<const char*>(&v), sizeof v);
    return s;
}

TEST(FoamFile, ReadsSizedUniformAndUnsizedListsBetweenComments) {
    TempDir tmp;
    FoamFile file(write(tmp, "lists", R"(/* a banner
   over two lines */
FoamFile { format ascii; class labelList; note "a; note"; }
// the lists
3 (1 2 // a comment inside
   3)
4{7}
(5 6)
2((0 1.5 -2e-3) (1e2 0 0))
)"));
    EXPECT_EQ(file.className(), "labelList");
    EXPECT_FALSE(file.isBinary());
    EXPECT_EQ(file.readLabelList("a"), (std::vector<Index>{1, 2, 3}));
    EXPECT_EQ(file.readLabelList("b"), (std::vector<Index>{7, 7, 7, 7}));
    EXPECT_EQ(file.readLabelList("c"), (std::vector<Index>{5, 6}));
    const auto v = file.readVectorList("d");
    ASSERT_EQ(v.size(), 2u);
    EXPECT_EQ(v[0], Vec3(0, 1.5, -2e-3));
    EXPECT_EQ(v[1], Vec3(100, 0, 0));
    EXPECT_EQ(file.peek(), '\0');
}

TEST(FoamFile, FileWithoutHeaderIsReadAsAscii) {
    TempDir tmp;
    FoamFile file(write(tmp, "owner", "2(0 1)\n"));
    EXPECT_EQ(file.className(), "");
    EXPECT_EQ(file.readLabelList("owner"), (std::vector<Index>{0, 1}));
}

TEST(FoamFile, ReadsBinaryWithTheSizesOfItsArch) {
    TempDir tmp;
    FoamFile labels(write(tmp, "labels",
                          "FoamFile { format binary; class labelList; arch \"LSB;label=64;scalar=32\"; }\n3\n(" +
                              raw<std::int64_t>({4, 5, 6}) + ")\n"));
    EXPECT_EQ(labels.readLabelList("labels"), (std::vector<Index>{4, 5, 6}));
    FoamFile points(write(tmp, "points",
                          "FoamFile { format binary; class vectorField; arch \"LSB;label=32;scalar=32\"; }\n2\n(" +
                              raw<float>({1, 2, 3, 0.5f, -1, 40}) + ")\n"));
    const auto p = points.readVectorList("points");
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p[1], Vec3(0.5, -1, 40));
}

TEST(FoamFile, SkipsDictionaryEntriesOfAnyShape) {
    TempDir tmp;
    FoamFile file(write(tmp, "dict", "FoamFile { class dictionary; }\n"
                                     "a List<word> 2(x y); b { c 1; d (1 2); } e \"q;uoted\"; f 3;\n"));
    for (const char* key : {"a", "b", "e"}) {
        EXPECT_EQ(file.readWord("key"), key);
        file.skipEntryValue();
    }
    EXPECT_EQ(file.readWord("key"), "f");
    EXPECT_EQ(file.readLabel("f"), 3);
}

TEST(FoamFile, ErrorsNameTheFileAndLine) {
    TempDir tmp;
    const auto path = write(tmp, "bad", "FoamFile { format ascii; }\n3\n(\n1\n2.5\n3\n)\n");
    FoamFile file(path);
    const std::string label = inputErrorOf([&] { file.readLabelList("owner"); });
    EXPECT_EQ(label, path.string() + ":5: expected a label (entry 1 of owner), found \"2.5\"");

    const std::string format = inputErrorOf([&] { FoamFile(write(tmp, "f", "FoamFile {\n format text;\n}\n")); });
    EXPECT_EQ(format, (tmp.path() / "f").string() + ":2: expected format ascii or binary, found \"text\"");

    const std::string comment = inputErrorOf([&] { FoamFile(write(tmp, "c", "\n/* never closed\n")); });
    EXPECT_EQ(comment, (tmp.path() / "c").string() + ":2: unterminated /* comment");

    const std::string shortBinary = inputErrorOf([&] {
        FoamFile f(write(tmp, "b", "FoamFile { format binary; }\n2\n(" + raw<std::int32_t>({1}) + ")"));
        f.readLabelList("owner");
    });
    EXPECT_NE(shortBinary.find("the binary data of owner claims 2 entries, but the 5 bytes left"), std::string::npos) << shortBinary;
}

}  // namespace
}  // namespace numels::mesh::test
