#pragma once
// The cells that give the values at points (probes, lineSample), the same
// whatever the number of ranks. On a whole mesh they are findCell's, as a
// serial run has them. On a distributed run's local mesh each rank looks for
// each point among the cells it owns (fields/CellLocator.hpp cellContains);
// of the cells that hold it over all ranks (two or more for a point on a
// face), the one with the nearest centre wins, the lowest global cell on a
// tie: findCell's cell wherever the nearest centre of all holds the point,
// as findCell starts from it. Only the rank that owns the winner gets a cell
// for the point, the others -1; a point no rank holds is outside the mesh
// on every rank alike. A local mesh's centres may differ from the whole
// mesh's by round-off, so a point equidistant from two centres (on a face
// between two equal cells) may fall in the other one than serially.
//   const PointCells located = locatePoints(mesh, points);   // collective
#include "Types.hpp"

#include <span>
#include <vector>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::functions {

struct PointCells {
    std::vector<Index> cell;   ///< per point: the local cell giving its value on this rank, or -1
    std::vector<bool> inMesh;  ///< per point: inside the whole mesh (the same on every rank)
};

/// Where each point's value comes from; collective on a local mesh.
PointCells locatePoints(const mesh::PolyMesh& mesh, std::span<const Vec3> points);

}  // namespace numels::functions
