#include "parallel/LocalMesh.hpp"

#include "InputError.hpp"
#include "parallel/Communicator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace numels::parallel {

namespace {

using mesh::CompactList;
using mesh::PolyMesh;

// The two ghost layers of one rank, each in increasing global order. `stamp`
// (one per cell, never reset) marks the layers with values unique to `rank`.
struct Ghosts {
    std::vector<Index> first, second;
};

Index otherCell(const PolyMesh& mesh, Index face, Index cell) {
    return mesh.owner()[face] == cell ? mesh.neighbour()[face] : mesh.owner()[face];
}

Ghosts ghostsOf(const PolyMesh& mesh, std::span<const int> cellRank, std::span<const Index> owned, int rank,
                std::vector<std::int64_t>& stamp) {
    const std::int64_t inFirst = 2 * static_cast<std::int64_t>(rank);
    const std::int64_t inSecond = inFirst + 1;
    Ghosts g;
    auto layerAround = [&](std::span<const Index> cells, std::int64_t mark, std::vector<Index>& layer) {
        for (const Index c : cells)
            for (const Index f : mesh.cellFaces()[c]) {
                if (f >= mesh.nInternalFaces()) continue;
                const Index o = otherCell(mesh, f, c);
                if (cellRank[o] == rank || stamp[o] == inFirst || stamp[o] == inSecond) continue;
                stamp[o] = mark;
                layer.push_back(o);
            }
        std::sort(layer.begin(), layer.end());
    };
    layerAround(owned, inFirst, g.first);
    layerAround(g.first, inSecond, g.second);
    return g;
}

// A polygon turned over: same first point, the others in reverse order.
std::vector<Index> reversed(std::span<const Index> points) {
    std::vector<Index> r(points.begin(), points.end());
    if (r.size() > 1) std::reverse(r.begin() + 1, r.end());
    return r;
}

struct LocalFace {
    Index owner = 0, neighbour = -1;
    Index global = 0;
    bool flip = false;  ///< seen from the global neighbour's side
};

}  // namespace

std::unique_ptr<PolyMesh> localMesh(const PolyMesh& mesh, std::span<const int> cellRank, const Communicator& comm) {
    return localMesh(mesh, cellRank, comm.rank(), comm.size(), &comm);
}

std::unique_ptr<PolyMesh> localMesh(const PolyMesh& mesh, std::span<const int> cellRank, int rank, int nRanks,
                                    const Communicator* comm) {
    const Index nCells = mesh.nCells();
    if (static_cast<Index>(cellRank.size()) != nCells)
        throw std::invalid_argument("localMesh: " + std::to_string(cellRank.size()) + " cell ranks for " +
                                    std::to_string(nCells) + " cells");
    std::vector<std::vector<Index>> owned(static_cast<std::size_t>(nRanks));
    for (Index c = 0; c < nCells; ++c) {
        if (cellRank[c] < 0 || cellRank[c] >= nRanks)
            throw std::invalid_argument("localMesh: cell " + std::to_string(c) + " on rank " +
                                        std::to_string(cellRank[c]) + " of " + std::to_string(nRanks));
        owned[static_cast<std::size_t>(cellRank[c])].push_back(c);
    }
    if (nRanks > 1 && mesh.findPatch(haloPatchName) >= 0)
        throw InputError(std::string("mesh: a patch is named \"") + haloPatchName +
                         "\", the name numels gives the outer faces of a distributed run's ghost cells; rename it");
    for (int q = 0; q < nRanks; ++q)
        if (owned[static_cast<std::size_t>(q)].empty())
            throw InputError("decomposition: rank " + std::to_string(q) + " of " + std::to_string(nRanks) +
                             " owns no cells (the mesh has " + std::to_string(nCells) +
                             "); run on fewer ranks or choose another decomposition");

    // Every rank's ghosts, to know which of our cells each one holds.
    std::vector<std::int64_t> stamp(static_cast<std::size_t>(nCells), -1);
    Ghosts mine;
    std::vector<std::vector<Index>> sendGlobal(static_cast<std::size_t>(nRanks));
    for (int q = 0; q < nRanks; ++q) {
        Ghosts g = ghostsOf(mesh, cellRank, owned[static_cast<std::size_t>(q)], q, stamp);
        if (q == rank) {
            mine = std::move(g);
            continue;
        }
        for (const auto* layer : {&g.first, &g.second})
            for (const Index c : *layer)
                if (cellRank[c] == rank) sendGlobal[static_cast<std::size_t>(q)].push_back(c);
    }

    auto partition = std::make_shared<MeshPartition>();
    partition->communicator = comm;
    partition->nGlobalCells = nCells;
    partition->nGlobalFaces = mesh.nFaces();
    std::vector<Index>& globalCell = partition->globalCell;
    const auto& ownedHere = owned[static_cast<std::size_t>(rank)];
    globalCell = ownedHere;
    globalCell.insert(globalCell.end(), mine.first.begin(), mine.first.end());
    globalCell.insert(globalCell.end(), mine.second.begin(), mine.second.end());
    partition->nOwnedCells = static_cast<Index>(ownedHere.size());
    const Index innerEnd = partition->nOwnedCells + static_cast<Index>(mine.first.size());
    std::vector<Index> local(static_cast<std::size_t>(nCells), -1);
    for (std::size_t i = 0; i < globalCell.size(); ++i) local[globalCell[i]] = static_cast<Index>(i);

    // Faces of the local cells: internal where both cells are here, `halo`
    // where the second layer meets a cell that is not, patches as they were.
    std::vector<LocalFace> internal, halo;
    std::vector<std::vector<LocalFace>> boundary(mesh.patches().size());
    for (Index f = 0; f < mesh.nFaces(); ++f) {
        const Index a = local[mesh.owner()[f]];
        if (f >= mesh.nInternalFaces()) {
            if (a >= 0) boundary[mesh.patchOfFace(f)].push_back({a, -1, f, false});
            continue;
        }
        const Index b = local[mesh.neighbour()[f]];
        if (a >= 0 && b >= 0)
            internal.push_back({std::min(a, b), std::max(a, b), f, a > b});
        else if (a >= 0 || b >= 0) {
            const Index here = a >= 0 ? a : b;
            if (here < innerEnd) throw std::logic_error("localMesh: an inner cell lost a neighbour");
            halo.push_back({here, -1, f, a < 0});
        }
    }
    std::sort(internal.begin(), internal.end(), [](const LocalFace& x, const LocalFace& y) {
        return x.owner != y.owner ? x.owner < y.owner : x.neighbour != y.neighbour ? x.neighbour < y.neighbour
                                                                                     : x.global < y.global;
    });

    const mesh::CyclicFaces& cyclic = mesh.cyclic();
    std::vector<std::vector<Index>> facePoints;
    std::vector<Index> owner, neighbour;
    mesh::CyclicFaces localCyclic;
    localCyclic.pairs = cyclic.pairs;
    std::vector<std::vector<Index>> neighbourSide;
    auto add = [&](const LocalFace& lf) {
        const Index k = mesh.cyclicIndex(lf.global);
        const auto points = mesh.faces()[lf.global];
        const bool isInternal = lf.neighbour >= 0;
        if (k >= 0 && isInternal) {
            localCyclic.faces.push_back(static_cast<Index>(owner.size()));
            localCyclic.shift.push_back(lf.flip ? Vec3(-cyclic.shift[k]) : cyclic.shift[k]);
            neighbourSide.push_back(lf.flip ? reversed(points) : std::vector<Index>(cyclic.neighbourPoints[k].begin(),
                                                                                     cyclic.neighbourPoints[k].end()));
        }
        if (!lf.flip)
            facePoints.emplace_back(points.begin(), points.end());
        else
            facePoints.push_back(reversed(k >= 0 ? cyclic.neighbourPoints[k] : points));
        owner.push_back(lf.owner);
        if (isInternal) neighbour.push_back(lf.neighbour);
        partition->globalFace.push_back(isInternal || lf.global >= mesh.nInternalFaces() ? lf.global : -1);
        partition->faceFlipped.push_back(lf.flip);
    };
    for (const auto& lf : internal) add(lf);
    std::vector<mesh::Patch> patches;
    for (std::size_t p = 0; p < boundary.size(); ++p) {
        const auto& global = mesh.patches()[p];
        patches.push_back({global.name, global.type, static_cast<Index>(owner.size()),
                           static_cast<Index>(boundary[p].size())});
        for (const auto& lf : boundary[p]) add(lf);
    }
    if (nRanks > 1) {
        patches.push_back({haloPatchName, mesh::PatchType::halo, static_cast<Index>(owner.size()),
                           static_cast<Index>(halo.size())});
        for (const auto& lf : halo) add(lf);
    }

    // Points that the local faces use, in their global order.
    std::vector<Index> used;
    for (const auto* lists : {&facePoints, &neighbourSide})
        for (const auto& face : *lists) used.insert(used.end(), face.begin(), face.end());
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    std::vector<Index> pointIndex(static_cast<std::size_t>(mesh.nPoints()), -1);
    std::vector<Vec3> points;
    points.reserve(used.size());
    for (const Index p : used) {
        pointIndex[p] = static_cast<Index>(points.size());
        points.push_back(mesh.points()[p]);
    }
    auto renumbered = [&](const std::vector<std::vector<Index>>& lists) {
        CompactList out;
        for (const auto& face : lists) {
            std::vector<Index> r(face.size());
            for (std::size_t i = 0; i < face.size(); ++i) r[i] = pointIndex[face[i]];
            out.append(r);
        }
        return out;
    };
    localCyclic.neighbourPoints = renumbered(neighbourSide);

    // Which of our cells each neighbouring rank holds, and which of its cells we do.
    for (int q = 0; q < nRanks; ++q) {
        if (q == rank) continue;
        HaloNeighbour n;
        n.rank = q;
        for (const Index c : sendGlobal[static_cast<std::size_t>(q)]) n.send.push_back(local[c]);
        for (Index c = partition->nOwnedCells; c < static_cast<Index>(globalCell.size()); ++c)
            if (cellRank[globalCell[c]] == q) n.receive.push_back(c);
        if (!n.send.empty() || !n.receive.empty()) partition->neighbours.push_back(std::move(n));
    }

    auto result = std::make_unique<PolyMesh>(std::move(points), renumbered(facePoints), std::move(owner),
                                             std::move(neighbour), std::move(patches), std::move(localCyclic));
    result->setPartition(std::move(partition));
    return result;
}

}  // namespace numels::parallel
