#include "Metis.hpp"

#include "InputError.hpp"
#include "mesh/PolyMesh.hpp"
#include "registry/Registrar.hpp"

#include <metis.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace numels::parallel {

Metis::Metis(const DecompositionContext&, const Dict& dict)
    : imbalance_(dict.get<double>("imbalance")) {
    if (!(imbalance_ >= 1.0 && imbalance_ <= 2.0))
        dict.sub("imbalance").fail("expected a load imbalance in [1, 2], e.g. 1.03, found " +
                                   std::to_string(imbalance_));
}

ParamSpec Metis::parameters() {
    ParamSpec spec;
    spec.optional("imbalance", ParamType::number, 1.03, "", "largest rank's cells / mean cells that METIS may give");
    return spec;
}

std::vector<int> Metis::partition(const mesh::PolyMesh& mesh, int nParts) const {
    const Index nCells = mesh.nCells();
    std::vector<int> rank(static_cast<std::size_t>(nCells), 0);
    if (nParts <= 1) return rank;

    // The cell graph in CSR form, one edge per neighbouring pair, weighted by
    // the faces between them (a periodic pair of a thin mesh has two).
    std::vector<std::vector<std::pair<idx_t, idx_t>>> adjacent(static_cast<std::size_t>(nCells));
    for (Index f = 0; f < mesh.nInternalFaces(); ++f) {
        const Index a = mesh.owner()[f], b = mesh.neighbour()[f];
        adjacent[a].emplace_back(static_cast<idx_t>(b), 1);
        adjacent[b].emplace_back(static_cast<idx_t>(a), 1);
    }
    std::vector<idx_t> xadj{0}, adjncy, adjwgt;
    for (auto& list : adjacent) {
        std::sort(list.begin(), list.end());
        for (std::size_t i = 0; i < list.size(); ++i) {
            if (i > 0 && list[i].first == list[i - 1].first) {
                ++adjwgt.back();
                continue;
            }
            adjncy.push_back(list[i].first);
            adjwgt.push_back(1);
        }
        xadj.push_back(static_cast<idx_t>(adjncy.size()));
    }

    idx_t nVertices = static_cast<idx_t>(nCells), nConstraints = 1, parts = nParts, cut = 0;
    std::vector<idx_t> part(static_cast<std::size_t>(nCells), 0);
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_SEED] = 1;
    options[METIS_OPTION_NUMBERING] = 0;
    options[METIS_OPTION_UFACTOR] = static_cast<idx_t>(std::lround((imbalance_ - 1.0) * 1000.0));
    const int status = METIS_PartGraphKway(&nVertices, &nConstraints, xadj.data(), adjncy.data(), nullptr, nullptr,
                                           adjwgt.data(), &parts, nullptr, nullptr, options, &cut, part.data());
    if (status != METIS_OK)
        throw RunError("metis could not decompose the mesh of " + std::to_string(nCells) + " cells into " +
                       std::to_string(nParts) + " parts (METIS status " + std::to_string(status) + ")");
    for (Index c = 0; c < nCells; ++c) rank[c] = static_cast<int>(part[c]);
    return rank;
}

namespace {
const registry::Registrar<Decomposition, Metis> registerMetis{
    "metis", "METIS k-way graph partitioning: equal cells, fewest faces between ranks (default)",
    Metis::parameters()};
}

}  // namespace numels::parallel
