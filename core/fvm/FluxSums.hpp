#pragma once
// Per-cell sums of a face flux, shared by the solver modes: the net outflow
// (divergence times V) and the cell Courant number.
#include "Export.hpp"
#include "Types.hpp"

#include <span>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::fvm {

/// div[c] = sum of the outward face fluxes of cell c (every face).
NUMELS_API void netOutflow(const mesh::PolyMesh& mesh, std::span<const double> flux, std::span<double> div);

/// OpenFOAM's Courant number, max over cells of 0.5 sum|F| dt / V; `work`
/// holds nCells values.
/// The Courant number of every cell, 0.5 sum_f |F_f| dt / V, into `courant` (nCells).
NUMELS_API void cellCourant(const mesh::PolyMesh& mesh, std::span<const double> flux, double deltaT,
                            std::span<double> courant);
NUMELS_API double maxCourant(const mesh::PolyMesh& mesh, std::span<const double> flux, double deltaT,
                             std::span<double> work);

}  // namespace numels::fvm
