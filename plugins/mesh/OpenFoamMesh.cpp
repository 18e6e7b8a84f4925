#include "OpenFoamMesh.hpp"

#include "FoamFile.hpp"
#include "InputError.hpp"
#include "mesh/CyclicJoin.hpp"
#include "mesh/PolyMesh.hpp"
#include "registry/Registrar.hpp"

#include <algorithm>

namespace numels::mesh {

namespace {

struct BoundaryEntry {
    std::string name, type, neighbourPatch;
    long long nFaces = -1, startFace = -1;
    int line = 0;
};

// boundary: N ( name { type wall; nFaces 50; startFace 4432; ... } ... )
std::vector<BoundaryEntry> readBoundary(FoamFile& file) {
    file.requireClass({"polyBoundaryMesh"});
    const long long n = file.readListSize("the patch list");
    file.expect('(', "\"(\" starting the patch list");
    std::vector<BoundaryEntry> out;
    while (file.peek() != ')') {
        if (file.peek() == '\0') file.fail("the patch list is not closed by \")\"");
        BoundaryEntry e;
        e.name = file.readWord("a patch name");
        e.line = file.line();
        file.expect('{', "\"{\" after patch name \"" + e.name + "\"");
        while (file.peek() != '}') {
            if (file.peek() == '\0') file.failAt(e.line, "patch \"" + e.name + "\" is not closed by \"}\"");
            const std::string key = file.readWord("a keyword in patch \"" + e.name + "\"");
            if (key == "type") {
                e.type = file.readWord("the type of patch \"" + e.name + "\"");
            } else if (key == "neighbourPatch") {
                e.neighbourPatch = file.readWord("the neighbourPatch of patch \"" + e.name + "\"");
            } else if (key == "nFaces" || key == "startFace") {
                const long long v = file.readLabel(key + " of patch \"" + e.name + "\"");
                if (v < 0) file.fail(key + " of patch \"" + e.name + "\" is negative");
                (key == "nFaces" ? e.nFaces : e.startFace) = v;
            } else {
                file.skipEntryValue();
                continue;
            }
            file.expect(';', "\";\" after " + key + " of patch \"" + e.name + "\"");
        }
        file.expect('}', "\"}\"");
        const char* missing = e.type.empty()  ? "type"
                              : e.nFaces < 0    ? "nFaces"
                              : e.startFace < 0 ? "startFace"
                                                : nullptr;
        if (missing) file.failAt(e.line, "patch \"" + e.name + "\" has no " + missing + " entry");
        out.push_back(e);
    }
    file.expect(')', "\")\"");
    if (n >= 0 && n != static_cast<long long>(out.size()))
        file.fail("the patch list says " + std::to_string(n) + " patches but holds " + std::to_string(out.size()));
    return out;
}

// The cyclic pairs, each once, as mesh.cyclic would give them: a cyclic patch
// needs a neighbourPatch that is cyclic and names it back.
nlohmann::json cyclicPairsOf(const FoamFile& file, const std::vector<BoundaryEntry>& entries) {
    nlohmann::json pairs = nlohmann::json::array();
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const BoundaryEntry& e = entries[i];
        if (e.type != "cyclic") continue;
        if (e.neighbourPatch.empty()) file.failAt(e.line, "cyclic patch \"" + e.name + "\" has no neighbourPatch entry");
        const auto other = std::find_if(entries.begin(), entries.end(),
                                        [&](const BoundaryEntry& x) { return x.name == e.neighbourPatch; });
        if (other == entries.end() || other->type != "cyclic" || other->neighbourPatch != e.name)
            file.failAt(e.line, "cyclic patch \"" + e.name + "\" names neighbourPatch \"" + e.neighbourPatch +
                                    "\", which is not a cyclic patch naming \"" + e.name + "\" back");
        if (static_cast<std::size_t>(other - entries.begin()) > i)
            pairs.push_back({{"patches", {e.name, e.neighbourPatch}}});
    }
    return pairs;
}

PatchType patchType(const FoamFile& file, const BoundaryEntry& e) {
    if (e.type == "patch") return PatchType::patch;
    if (e.type == "wall") return PatchType::wall;
    if (e.type == "empty") return PatchType::empty;
    if (e.type == "symmetryPlane" || e.type == "symmetry") return PatchType::symmetry;
    if (e.type == "cyclic") return PatchType::patch;  // joined to its neighbourPatch after the mesh is built
    file.failAt(e.line, "patch \"" + e.name + "\" has type \"" + e.type +
                            "\", which numels does not support; supported types: cyclic, empty, patch, symmetry, "
                            "symmetryPlane, wall");
}

}  // namespace

ParamSpec OpenFoamMesh::parameters() {
    ParamSpec spec;
    spec.optional("path", ParamType::string, "constant/polyMesh", "",
                  "the polyMesh folder (points, faces, owner, neighbour, boundary), relative to the case");
    return spec;
}

OpenFoamMesh::OpenFoamMesh(const MeshSourceContext& context, const Dict& dict) {
    const std::string given = dict.get<std::string>("path");
    const std::filesystem::path path = given;
    dir_ = path.is_absolute() ? path : context.caseDir / path;
    if (!std::filesystem::is_directory(dir_))
        dict.fail("no OpenFOAM mesh folder \"" + dir_.string() +
                      "\" (expected points, faces, owner, neighbour and boundary in it)",
                  "path");
    // A case folder (or its constant/) given for the polyMesh folder.
    if (!std::filesystem::exists(dir_ / "faces") && !std::filesystem::exists(dir_ / "faces.gz"))
        for (const char* below : {"constant/polyMesh", "polyMesh"})
            if (std::filesystem::is_directory(dir_ / below)) {
                std::string hint = given;
                while (hint.size() > 1 && hint.back() == '/') hint.pop_back();
                dict.fail("\"" + given + "\" is not a polyMesh folder (no faces file in it), but it holds " + below +
                              ": did you mean \"" + hint + "/" + below + "\"?",
                          "path");
            }
}

std::unique_ptr<PolyMesh> OpenFoamMesh::build() const { return read(dir_); }

namespace {

// Cell labels of owner and neighbour: the owner header's note gives nCells
// (OpenFOAM writes it); without one, a cell has at least 4 faces and a face
// at most 2 cells, so nCells <= nFaces / 2 bounds every label before any
// array is sized from one.
ListBounds cellBounds(const FoamFile& owner, Index nFaces) {
    ListBounds b;
    b.labelMeaning = "cell label";
    const long long noted = owner.noteCount("nCells");
    if (noted >= 0) {
        b.maxLabel = noted - 1;
        b.maxLabelReason = "the owner header's note says nCells:" + std::to_string(noted) +
                           "; remove the note if it is stale";
    } else {
        b.maxLabel = nFaces / 2 - 1;
        b.maxLabelReason = "faces holds " + std::to_string(nFaces) + " faces, and each cell needs at least 4";
    }
    return b;
}

// Every cell from 0 to the largest label needs at least 4 faces.
void checkCellFaces(const FoamFile& ownerFile, const std::vector<Index>& owner, const std::vector<Index>& neighbour) {
    Index nCells = 0;
    for (Index c : owner) nCells = std::max(nCells, c + 1);
    for (Index c : neighbour) nCells = std::max(nCells, c + 1);
    std::vector<int> count(static_cast<std::size_t>(nCells), 0);
    for (Index c : owner) ++count[c];
    for (Index c : neighbour) ++count[c];
    for (Index c = 0; c < nCells; ++c)
        if (count[c] < 4)
            ownerFile.failFile("cell " + std::to_string(c) + " has " + std::to_string(count[c]) +
                               " faces in owner and neighbour (the largest cell label is " +
                               std::to_string(nCells - 1) + "); every cell needs at least 4");
}

}  // namespace

std::unique_ptr<PolyMesh> OpenFoamMesh::read(const std::filesystem::path& dir) {
    // Each count is checked against the files read before it, so that nothing
    // is sized from a label or count a corrupt file makes up.
    FoamFile pointsFile(dir / "points");
    pointsFile.requireClass({"vectorField"});
    std::vector<Vec3> points = pointsFile.readVectorList("points");

    FoamFile facesFile(dir / "faces");
    facesFile.requireClass({"faceList", "faceCompactList"});
    CompactList faces = facesFile.readFaces(static_cast<long long>(points.size()));
    const Index nFaces = faces.size();

    FoamFile ownerFile(dir / "owner");
    ownerFile.requireClass({"labelList"});
    ListBounds ownerBounds = cellBounds(ownerFile, nFaces);
    ownerBounds.maxSize = nFaces;
    ownerBounds.maxSizeReason = "faces holds " + std::to_string(nFaces) + " faces";
    std::vector<Index> owner = ownerFile.readLabelList("owner", ownerBounds);
    if (static_cast<Index>(owner.size()) != nFaces)
        ownerFile.failAt(ownerFile.listLine(), "holds " + std::to_string(owner.size()) + " owners, but faces holds " +
                                                   std::to_string(nFaces) + " faces");

    FoamFile neighbourFile(dir / "neighbour");
    neighbourFile.requireClass({"labelList"});
    ListBounds neighbourBounds = ownerBounds;
    neighbourBounds.maxSizeReason = "faces holds only " + std::to_string(nFaces) + " faces";
    std::vector<Index> neighbour = neighbourFile.readLabelList("neighbour", neighbourBounds);
    checkCellFaces(ownerFile, owner, neighbour);

    FoamFile boundaryFile(dir / "boundary");
    std::vector<Patch> patches;
    Index next = static_cast<Index>(neighbour.size());
    const auto entries = readBoundary(boundaryFile);
    const nlohmann::json cyclicPairs = cyclicPairsOf(boundaryFile, entries);
    for (const auto& e : entries) {
        const PatchType type = patchType(boundaryFile, e);
        // An empty patch may start anywhere (OpenFOAM writes the end of the face list).
        if (e.nFaces > 0 && e.startFace != next)
            boundaryFile.failAt(e.line, "patch \"" + e.name + "\" starts at face " + std::to_string(e.startFace) +
                                            ", expected " + std::to_string(next) +
                                            " (patches follow the internal faces, without gaps)");
        if (e.nFaces > nFaces - next)
            boundaryFile.failAt(e.line, "patch \"" + e.name + "\" has " + std::to_string(e.nFaces) +
                                            " faces, but only " + std::to_string(nFaces - next) +
                                            " faces are left after face " + std::to_string(next));
        patches.push_back({e.name, type, next, static_cast<Index>(e.nFaces)});
        next += static_cast<Index>(e.nFaces);
    }
    if (next != nFaces)
        boundaryFile.fail("the patches end at face " + std::to_string(next) + ", but faces holds " +
                          std::to_string(nFaces) + " faces");

    try {
        auto mesh = std::make_unique<PolyMesh>(std::move(points), std::move(faces), std::move(owner),
                                               std::move(neighbour), std::move(patches));
        if (cyclicPairs.empty()) return mesh;
        return joinCyclicPatches(*mesh, Dict::fromJson(cyclicPairs, (dir / "boundary").string(), "cyclic"));
    } catch (const InputError& e) {
        throw InputError(dir.string() + ": " + e.what());
    }
}

namespace {
const registry::Registrar<MeshSource, OpenFoamMesh> registerOpenFoam{
    "openfoam", "an OpenFOAM polyMesh folder (ascii or binary)", OpenFoamMesh::parameters()};
}

}  // namespace numels::mesh
