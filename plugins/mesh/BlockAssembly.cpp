#include "BlockAssembly.hpp"

#include "InputError.hpp"
#include "PointMerger.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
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
    Index index;  ///< face of the side, 0 .. nSideFaces-1
    Index cell;
    std::array<Index, 4> points;  ///< merged ids, outward from `cell`
    std::array<Index, 4> key;     ///< sorted points: equal for the two sides of a shared face
};

// What became of the faces of one block side.
struct SideUse {
    Index nNamedShared = 0, nUnnamedBoundary = 0;
    Index otherBlock = -1;
    std::string namedShared;  ///< the patch named for a face another block shares
};

std::string show(const Vec3& x) {
    std::ostringstream s;
    s << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
    return s.str();
}

}  // namespace

std::unique_ptr<PolyMesh> assembleBlocks(const std::vector<const StructuredBlock*>& blocks,
                                         const std::vector<std::pair<std::string, PatchType>>& patchList) {
    const Index nBlocks = static_cast<Index>(blocks.size());
    std::vector<Index> pointStart(nBlocks + 1, 0), cellStart(nBlocks + 1, 0);
    for (Index b = 0; b < nBlocks; ++b) {
        pointStart[b + 1] = pointStart[b] + blocks[b]->nPoints();
        cellStart[b + 1] = cellStart[b] + blocks[b]->nCells();
    }

    // Points of all blocks, then merged where blocks touch.
    std::vector<Vec3> raw;
    std::vector<Index> group;
    raw.reserve(pointStart[nBlocks]);
    group.reserve(pointStart[nBlocks]);
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for (Index b = 0; b < nBlocks; ++b) {
        const StructuredBlock& block = *blocks[b];
        for (Index k = 0; k <= block.nk(); ++k)
            for (Index j = 0; j <= block.nj(); ++j)
                for (Index i = 0; i <= block.ni(); ++i) {
                    const Vec3 x = block.point(i, j, k);
                    lo = lo.cwiseMin(x);
                    hi = hi.cwiseMax(x);
                    raw.push_back(x);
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
        const StructuredBlock& block = *blocks[b];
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
        const StructuredBlock& block = *blocks[b];
        for (int s = 0; s < StructuredBlock::nSides; ++s)
            for (Index f = 0; f < block.nSideFaces(s); ++f) {
                const auto [i, j, k] = block.sideCell(s, f);
                SideFace face{b, s, f, cellStart[b] + block.cellIndex(i, j, k), global(b, block.cellSide(i, j, k, s)), {}};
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
    std::vector<SideUse> use(nBlocks * StructuredBlock::nSides);
    for (std::size_t a = 0; a < order.size();) {
        std::size_t e = a + 1;
        while (e < order.size() && sides[order[e]].key == sides[order[a]].key) ++e;
        const SideFace& f0 = sides[order[a]];
        if (e - a == 1) {
            onBoundary[order[a]] = 1;
            if (blocks[f0.block]->facePatch(f0.side, f0.index).empty())
                ++use[f0.block * StructuredBlock::nSides + f0.side].nUnnamedBoundary;
        } else {
            const SideFace& f1 = sides[order[a + 1]];
            Vec3 centre = Vec3::Zero();
            for (Index p : f0.points) centre += merger.mergedPoints()[p] / 4.0;
            if (e - a > 2)
                throw InputError(blocks[f0.block]->whereBlock() + ": the face at " + show(centre) + " is shared by " +
                                 std::to_string(e - a) + " block sides (blocks " + std::to_string(f0.block) + ", " +
                                 std::to_string(f1.block) + ", " + std::to_string(sides[order[a + 2]].block) +
                                 "); do blocks overlap?");
            if (f0.cell == f1.cell)
                throw InputError(blocks[f0.block]->whereBlock() + ": a cell meets itself across the face at " +
                                 show(centre) + " (a block collapsed to zero thickness?)");
            const SideFace& own = f0.cell < f1.cell ? f0 : f1;
            const SideFace& nei = f0.cell < f1.cell ? f1 : f0;
            internal.push_back({own.cell, nei.cell, own.points});
            for (const SideFace* f : {&f0, &f1}) {
                const std::string& named = blocks[f->block]->facePatch(f->side, f->index);
                if (named.empty()) continue;
                SideUse& u = use[f->block * StructuredBlock::nSides + f->side];
                ++u.nNamedShared;
                u.namedShared = named;
                u.otherBlock = (f == &f0 ? f1 : f0).block;
            }
        }
        a = e;
    }

    // Every boundary face must be named; a named face must be on the boundary.
    for (Index b = 0; b < nBlocks; ++b)
        for (int s = 0; s < StructuredBlock::nSides; ++s) {
            const SideUse& u = use[b * StructuredBlock::nSides + s];
            const StructuredBlock& block = *blocks[b];
            const std::string& side = StructuredBlock::sideNames()[s];
            if (u.nNamedShared > 0)
                throw InputError(block.whereSides() + "." + side + ": side " + side + " of block " + std::to_string(b) +
                                 " is named \"" + u.namedShared + "\", but " + std::to_string(u.nNamedShared) + " of its " +
                                 std::to_string(block.nSideFaces(s)) + " faces are shared with block " +
                                 std::to_string(u.otherBlock) + " (internal faces); remove the name");
            if (u.nUnnamedBoundary > 0)
                throw InputError(block.whereSides() + ": side " + side + " of block " + std::to_string(b) +
                                 " is on the boundary (" + std::to_string(u.nUnnamedBoundary) + " of its " +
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
    for (const auto& [name, type] : patchList) {
        Patch p{name, type, faces.size(), 0};
        for (std::size_t f = 0; f < sides.size(); ++f)
            if (onBoundary[f] && blocks[sides[f].block]->facePatch(sides[f].side, sides[f].index) == name) {
                faces.append(sides[f].points);
                owner.push_back(sides[f].cell);
            }
        p.size = faces.size() - p.start;
        patches.push_back(p);
    }
    return std::make_unique<PolyMesh>(merger.mergedPoints(), std::move(faces), std::move(owner), std::move(neighbour),
                                      std::move(patches));
}

}  // namespace numels::mesh
