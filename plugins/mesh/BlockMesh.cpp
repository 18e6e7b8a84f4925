#include "BlockMesh.hpp"

#include "InputError.hpp"
#include "PointMerger.hpp"
#include "dictionary/Suggest.hpp"
#include "registry/Registrar.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>

namespace numels::mesh {

namespace {

constexpr double mergeTolerance = 1e-9;  // relative to the diagonal of the mesh's bounding box

struct FaceRecord {
    Index owner, neighbour;
    std::array<Index, 4> points;
};

// A cell face on a block side, before we know whether another block shares it.
struct SideFace {
    Index block;
    int side;
    Index cell;
    std::array<Index, 4> points;  ///< merged ids, outward from `cell`
    std::array<Index, 4> key;     ///< sorted points: equal for the two sides of a shared face
};

// What became of the faces of one block side.
struct SideUse {
    Index nShared = 0, nBoundary = 0;
    Index otherBlock = -1;
};

std::string show(const Vec3& x) {
    std::ostringstream s;
    s << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
    return s.str();
}

}  // namespace

ParamSpec BlockMesh::parameters() {
    ParamSpec spec;
    spec.required("blocks", ParamType::objectList, "",
                  "the blocks: {\"min\", \"max\"} or {\"vertices\"}, with \"cells\", \"grading\", \"patches\"")
        .required("patches", ParamType::object, "",
                  "every patch with its type: {\"inlet\": {\"type\": \"patch\"}, ...}")
        .optional("scale", ParamType::number, 1.0, "", "factor applied to all coordinates")
        .optional("refinement", ParamType::number, 1.0, "",
                  "factor applied to every block's cell counts, rounded (2: twice as fine; 0.5: half); "
                  "a direction of one cell, the empty one of a 2-D case, stays one cell");
    return spec;
}

BlockMesh::BlockMesh(const MeshSourceContext&, const Dict& dict) {
    const double scale = dict.get<double>("scale");
    if (!(scale > 0)) dict.fail("expected a positive factor, found " + Dict::show(dict.json().at("scale")), "scale");

    const Dict declared = dict.sub("patches");
    ParamSpec patchSpec;
    patchSpec.choice("type", {"empty", "patch", "symmetry", "symmetryPlane", "wall"}, "", "the patch type");
    std::vector<std::string> declaredNames;
    for (const auto& name : declared.keys()) {
        const Dict p = declared.sub(name).validated(patchSpec, "patch \"" + name + "\"");
        patches_.emplace_back(name, parsePatchType(p.get<std::string>("type"), p.where("type")));
        declaredNames.push_back(name);
    }

    const auto list = dict.list("blocks");
    if (list.empty()) dict.fail("expected at least one block", "blocks");
    const double refinement = dict.get<double>("refinement");
    if (!(refinement > 0))
        dict.fail("expected a positive factor, found " + Dict::show(dict.json().at("refinement")), "refinement");
    for (const auto& b : list) blocks_.emplace_back(b, scale, refinement);

    std::set<std::string> used;
    long long nCells = 0, nPoints = 0;
    for (const auto& b : blocks_) {
        nCells += b.nCells();
        nPoints += b.nPoints();
        for (int s = 0; s < HexBlock::nSides; ++s) {
            const std::string& name = b.patch(s);
            if (name.empty()) continue;
            if (std::find(declaredNames.begin(), declaredNames.end(), name) == declaredNames.end())
                throw InputError(b.where() + "." + HexBlock::sideNames()[s] + ": patch \"" + name +
                                 "\" is not declared in mesh.patches;" + dictionary::didYouMean(name, declaredNames) +
                                 "\n  declared patches: " + dictionary::joinNames(declaredNames) +
                                 "\n  declare it with its type, e.g. \"" + name + "\": {\"type\": \"wall\"}");
            used.insert(name);
        }
    }
    if (nPoints > std::numeric_limits<Index>::max() / 4)
        dict.fail("too many cells (" + std::to_string(nCells) + ") for the mesh index type (build with NUMELS_INDEX64)",
                  "blocks");
    for (const auto& name : declaredNames)
        if (!used.count(name)) {
            std::vector<std::string> others(used.begin(), used.end());
            declared.fail("patch \"" + name + "\" is declared but no block side names it;" +
                              dictionary::didYouMean(name, others) + "\n  remove it, or name it on a block side",
                          name);
        }
}

std::unique_ptr<PolyMesh> BlockMesh::build() const {
    const Index nBlocks = static_cast<Index>(blocks_.size());
    std::vector<Index> pointStart(nBlocks + 1, 0), cellStart(nBlocks + 1, 0);
    for (Index b = 0; b < nBlocks; ++b) {
        pointStart[b + 1] = pointStart[b] + blocks_[b].nPoints();
        cellStart[b + 1] = cellStart[b] + blocks_[b].nCells();
    }

    // Points of all blocks, then merged where blocks touch.
    std::vector<Vec3> raw;
    std::vector<Index> group;
    raw.reserve(pointStart[nBlocks]);
    group.reserve(pointStart[nBlocks]);
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for (Index b = 0; b < nBlocks; ++b) {
        const HexBlock& block = blocks_[b];
        for (const Vec3& v : block.vertices()) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
        for (Index k = 0; k <= block.nk(); ++k)
            for (Index j = 0; j <= block.nj(); ++j)
                for (Index i = 0; i <= block.ni(); ++i) {
                    raw.push_back(block.point(i, j, k));
                    group.push_back(b);
                }
    }
    PointMerger merger(mergeTolerance * (hi - lo).norm());
    const std::vector<Index> id = merger.merge(raw, group);
    auto global = [&](Index b, std::array<Index, 4> local) {
        for (Index& p : local) p = id[pointStart[b] + p];
        return local;
    };

    // Faces between the cells of one block: the + side of the lower cell.
    std::vector<FaceRecord> internal;
    for (Index b = 0; b < nBlocks; ++b) {
        const HexBlock& block = blocks_[b];
        const Index di = 1, dj = block.ni(), dk = block.ni() * block.nj();
        for (Index k = 0; k < block.nk(); ++k)
            for (Index j = 0; j < block.nj(); ++j)
                for (Index i = 0; i < block.ni(); ++i) {
                    const Index c = cellStart[b] + block.cellIndex(i, j, k);
                    if (i + 1 < block.ni()) internal.push_back({c, c + di, global(b, block.cellSide(i, j, k, 1))});
                    if (j + 1 < block.nj()) internal.push_back({c, c + dj, global(b, block.cellSide(i, j, k, 3))});
                    if (k + 1 < block.nk()) internal.push_back({c, c + dk, global(b, block.cellSide(i, j, k, 5))});
                }
    }

    // Faces on block sides, matched by their (merged) points.
    std::vector<SideFace> sides;
    for (Index b = 0; b < nBlocks; ++b) {
        const HexBlock& block = blocks_[b];
        for (int s = 0; s < HexBlock::nSides; ++s)
            for (Index f = 0; f < block.nSideFaces(s); ++f) {
                const auto [i, j, k] = block.sideCell(s, f);
                SideFace face{b, s, cellStart[b] + block.cellIndex(i, j, k), global(b, block.cellSide(i, j, k, s)), {}};
                face.key = face.points;
                std::sort(face.key.begin(), face.key.end());
                sides.push_back(face);
            }
    }
    std::vector<Index> order(sides.size());
    std::iota(order.begin(), order.end(), Index(0));
    std::sort(order.begin(), order.end(), [&](Index a, Index b) {
        return sides[a].key != sides[b].key ? sides[a].key < sides[b].key : a < b;
    });
    std::vector<char> onBoundary(sides.size(), 0);
    std::vector<SideUse> use(nBlocks * HexBlock::nSides);
    for (std::size_t a = 0; a < order.size();) {
        std::size_t e = a + 1;
        while (e < order.size() && sides[order[e]].key == sides[order[a]].key) ++e;
        const SideFace& f0 = sides[order[a]];
        if (e - a == 1) {
            onBoundary[order[a]] = 1;
            ++use[f0.block * HexBlock::nSides + f0.side].nBoundary;
        } else {
            const SideFace& f1 = sides[order[a + 1]];
            Vec3 centre = Vec3::Zero();
            for (Index p : f0.points) centre += merger.mergedPoints()[p] / 4.0;
            if (e - a > 2)
                throw InputError(blocks_[f0.block].whereBlock() + ": the face at " + show(centre) + " is shared by " +
                                 std::to_string(e - a) + " block sides (blocks " + std::to_string(f0.block) + ", " +
                                 std::to_string(f1.block) + ", " + std::to_string(sides[order[a + 2]].block) +
                                 "); do blocks overlap?");
            if (f0.cell == f1.cell)
                throw InputError(blocks_[f0.block].whereBlock() + ": a cell meets itself across the face at " +
                                 show(centre) + " (a block collapsed to zero thickness?)");
            const SideFace& own = f0.cell < f1.cell ? f0 : f1;
            const SideFace& nei = f0.cell < f1.cell ? f1 : f0;
            internal.push_back({own.cell, nei.cell, own.points});
            for (const SideFace* f : {&f0, &f1}) {
                SideUse& u = use[f->block * HexBlock::nSides + f->side];
                ++u.nShared;
                u.otherBlock = (f == &f0 ? f1 : f0).block;
            }
        }
        a = e;
    }

    // Every boundary side must be named; a named side must be on the boundary.
    for (Index b = 0; b < nBlocks; ++b)
        for (int s = 0; s < HexBlock::nSides; ++s) {
            const SideUse& u = use[b * HexBlock::nSides + s];
            const HexBlock& block = blocks_[b];
            const std::string& side = HexBlock::sideNames()[s];
            if (!block.patch(s).empty() && u.nShared > 0)
                throw InputError(block.where() + "." + side + ": side " + side + " of block " + std::to_string(b) +
                                 " is named \"" + block.patch(s) + "\", but " + std::to_string(u.nShared) + " of its " +
                                 std::to_string(block.nSideFaces(s)) + " faces are shared with block " +
                                 std::to_string(u.otherBlock) + " (internal faces); remove the name");
            if (block.patch(s).empty() && u.nBoundary > 0)
                throw InputError(block.where() + ": side " + side + " of block " + std::to_string(b) +
                                 " is on the boundary (" + std::to_string(u.nBoundary) + " of its " +
                                 std::to_string(block.nSideFaces(s)) + " faces), but no patch is named for it; add "
                                 "e.g. \"" + side + "\": \"walls\" to its patches, or, if it should join another "
                                 "block, give the two sides the same cells and grading");
        }

    std::sort(internal.begin(), internal.end(), [](const FaceRecord& a, const FaceRecord& b) {
        return a.owner != b.owner ? a.owner < b.owner : a.neighbour < b.neighbour;
    });

    CompactList faces;
    std::vector<Index> owner, neighbour;
    faces.reserve(internal.size() + sides.size(), 4 * (internal.size() + sides.size()));
    for (const auto& f : internal) {
        faces.append(f.points);
        owner.push_back(f.owner);
        neighbour.push_back(f.neighbour);
    }
    std::vector<Patch> patches;
    for (const auto& [name, type] : patches_) {
        Patch p{name, type, faces.size(), 0};
        for (std::size_t f = 0; f < sides.size(); ++f)
            if (onBoundary[f] && blocks_[sides[f].block].patch(sides[f].side) == name) {
                faces.append(sides[f].points);
                owner.push_back(sides[f].cell);
            }
        p.size = faces.size() - p.start;
        patches.push_back(p);
    }
    return std::make_unique<PolyMesh>(merger.mergedPoints(), std::move(faces), std::move(owner), std::move(neighbour),
                                      std::move(patches));
}

namespace {
const registry::Registrar<MeshSource, BlockMesh> registerBlock{
    "block", "multi-block hexahedral generator (boxes or 8-vertex blocks, simpleGrading)", BlockMesh::parameters()};
}

}  // namespace numels::mesh
