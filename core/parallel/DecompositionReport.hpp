#pragma once
// What a decomposition costs, as decomposePar reports it, before a run on a
// cluster: cells, ghost cells and neighbouring ranks of every rank, the load
// imbalance, and the faces between ranks. Every rank's local mesh is built in
// this one process.
//   numels check CASE --ranks 8
#include "Export.hpp"
#include "Types.hpp"
#include "dictionary/Dict.hpp"

#include <memory>
#include <ostream>
#include <span>
#include <string>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::parallel {

class Decomposition;

/// The case's `decomposition` (metis when the key is absent), its keys checked.
NUMELS_API std::unique_ptr<Decomposition> makeDecomposition(const Dict& caseDict);
/// Its name ("metis", "simple").
NUMELS_API std::string decompositionName(const Dict& caseDict);

struct DecompositionSummary {
    int ranks = 0;
    Index maxCells = 0, minCells = 0;
    double imbalance = 0.0;   ///< max cells / mean cells
    Index ghostCells = 0;     ///< over all ranks
    Index facesBetween = 0;   ///< internal faces whose cells are on two ranks
    int maxNeighbours = 0;
};

/// Decompose `mesh` for `nRanks` and describe the result on `out`.
NUMELS_API DecompositionSummary reportDecomposition(const mesh::PolyMesh& mesh, const Decomposition& method,
                                                    const std::string& methodName, int nRanks, std::ostream& out);

}  // namespace numels::parallel
