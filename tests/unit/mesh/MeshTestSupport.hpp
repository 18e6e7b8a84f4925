#pragma once
// Helpers shared by the mesh tests: a one-cell mesh from its faces, meshes
// from case.json text through the meshSource registry, fixture paths and a
// temporary folder removed at the end of the test.
#include "InputError.hpp"
#include "dictionary/Dict.hpp"
#include "mesh/MeshSource.hpp"
#include "mesh/PolyMesh.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

namespace numels::mesh::test {

inline std::filesystem::path fixture(const std::string& name) {
    return std::filesystem::path(NUMELS_SOURCE_DIR) / "tests" / "fixtures" / "mesh" / name;
}

/// A mesh of one cell: every face is a boundary face of patch "walls".
inline PolyMesh oneCell(std::vector<Vec3> points, std::initializer_list<std::initializer_list<Index>> faces) {
    CompactList list;
    for (const auto& f : faces) list.append(f);
    std::vector<Index> owner(list.size(), 0);
    const Index n = list.size();
    return PolyMesh(std::move(points), std::move(list), std::move(owner), {}, {{"walls", PatchType::wall, 0, n}});
}

/// Builds the mesh of `"mesh": {...}` given as JSON text.
inline std::unique_ptr<PolyMesh> meshFromJson(const std::string& meshJson,
                                              const std::filesystem::path& caseDir = ".") {
    const Dict root = Dict::parse("{\"mesh\": " + meshJson + "}", "case.json");
    const auto source = registry::Registry<MeshSource>::instance().create({caseDir}, root.sub("mesh"));
    return source->build();
}

/// The message of the InputError that `f` throws ("" if it throws none).
template <class F> std::string inputErrorOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

/// A fresh folder under the system temporary folder, removed on destruction.
class TempDir {
public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                ("numels_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                 std::to_string(::getpid()));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

inline std::string readText(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeText(const std::filesystem::path& file, const std::string& text) {
    std::ofstream(file, std::ios::binary) << text;
}

inline constexpr const char* polyMeshFiles[] = {"points", "faces", "owner", "neighbour", "boundary"};

// A copy of a fixture's polyMesh folder in `dir`, to be spoilt by a test.
inline std::filesystem::path copyPolyMesh(const std::string& fixtureName, const std::filesystem::path& dir) {
    const auto to = dir / "constant" / "polyMesh";
    std::filesystem::create_directories(to);
    for (const char* f : polyMeshFiles)
        std::filesystem::copy_file(fixture(fixtureName) / "constant/polyMesh" / f, to / f);
    return to;
}

// Replaces the first occurrence of `from` in a file by `to`.
inline void edit(const std::filesystem::path& file, const std::string& from, const std::string& to) {
    std::string text = readText(file);
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    writeText(file, text);
}

// 1-based line of the first occurrence of `what` in a file.
inline int lineOf(const std::filesystem::path& file, const std::string& what) {
    const std::string text = readText(file);
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find(what), '\n'));
}

}  // namespace numels::mesh::test
