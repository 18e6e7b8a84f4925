#include "parallel/DecompositionReport.hpp"

#include "mesh/PolyMesh.hpp"
#include "parallel/Decomposition.hpp"
#include "parallel/LocalMesh.hpp"

#include <algorithm>
#include <cstdio>

namespace numels::parallel {

std::unique_ptr<Decomposition> makeDecomposition(const Dict& caseDict) {
    const Dict d = caseDict.has("decomposition")
                       ? caseDict.sub("decomposition")
                       : Dict::fromJson("metis", caseDict.file(), caseDict.path("decomposition"));
    return registry::Registry<Decomposition>::instance().create({}, d);
}

std::string decompositionName(const Dict& caseDict) {
    return caseDict.has("decomposition") ? registry::typeOf(caseDict.sub("decomposition"), Decomposition::family)
                                         : "metis";
}

DecompositionSummary reportDecomposition(const mesh::PolyMesh& mesh, const Decomposition& method,
                                         const std::string& methodName, int nRanks, std::ostream& out) {
    const auto ranks = method.partition(mesh, nRanks);
    DecompositionSummary s;
    s.ranks = nRanks;
    for (Index f = 0; f < mesh.nInternalFaces(); ++f)
        if (ranks[mesh.owner()[f]] != ranks[mesh.neighbour()[f]]) ++s.facesBetween;
    char line[160];
    std::snprintf(line, sizeof(line), "Decomposition for %d ranks (%s):\n  %6s %10s %10s %10s\n", nRanks,
                  methodName.c_str(), "rank", "cells", "ghosts", "neighbours");
    out << line;
    s.minCells = mesh.nCells();
    for (int r = 0; r < nRanks; ++r) {
        const auto local = localMesh(mesh, ranks, r, nRanks, nullptr);
        const auto& part = *local->partition();
        const Index ghosts = local->nCells() - part.nOwnedCells;
        s.maxCells = std::max(s.maxCells, part.nOwnedCells);
        s.minCells = std::min(s.minCells, part.nOwnedCells);
        s.ghostCells += ghosts;
        s.maxNeighbours = std::max(s.maxNeighbours, static_cast<int>(part.neighbours.size()));
        std::snprintf(line, sizeof(line), "  %6d %10ld %10ld %10zu\n", r, static_cast<long>(part.nOwnedCells),
                      static_cast<long>(ghosts), part.neighbours.size());
        out << line;
    }
    s.imbalance = s.maxCells / (static_cast<double>(mesh.nCells()) / nRanks);
    std::snprintf(line, sizeof(line),
                  "  imbalance (max / mean cells) %.3f; ghost cells %.1f %% of the mesh; faces between ranks %ld "
                  "of %ld internal\n",
                  s.imbalance, 100.0 * s.ghostCells / mesh.nCells(), static_cast<long>(s.facesBetween),
                  static_cast<long>(mesh.nInternalFaces()));
    out << line;
    return s;
}

}  // namespace numels::parallel
