#pragma once
// The cells that give the values at points (probes, lineSample), the same
// whatever the number of ranks. Of the cells that hold a point (two or more
// for a point on a face; fields/CellLocator.hpp cellContains), the one with
// the nearest centre gives its value, and centres equally near to 1e-9 of
// the cell's size are a tie that the lowest cell of the whole mesh wins: a
// point on a face between two equal cells (a centreline on an even grid)
// takes the same cell on any number of ranks, although a local mesh's
// centres differ from the whole mesh's by round-off. On a distributed run's
// local mesh each rank looks among the cells it owns; only the rank that
// owns the winner gets a cell for the point, the others -1; a point no rank
// holds is outside the mesh on every rank alike.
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
