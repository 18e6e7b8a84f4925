#pragma once
// The cells an infinite straight line crosses and the length of it in each,
// from the cells' tetrahedra (CellTetrahedra.hpp), which tile the mesh
// exactly: the lengths sum to the line's length in the mesh. A line that
// runs in a face between two tetrahedra (a gauge at a cell centre's x on a
// uniform 2-D mesh does) is counted once: it is taken as moved an
// infinitesimal step along a fixed oblique vector, which puts it on one side.
// On a distributed run's local mesh only the owned cells are followed: the
// rank's part of the line, the ranks' parts adding up to the whole.
#include "Types.hpp"

#include <vector>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::functions {

struct LineCrossing {
    struct Piece {
        Index cell;
        double length;  ///< [m]
    };
    std::vector<Piece> pieces;  ///< one per crossed owned cell, by cell index
    double lowest = 0;          ///< the smallest l of x = point + l direction in those cells
    bool hitsMesh = false;      ///< some owned cell is crossed
};

/// The crossing of the line through `point` along the unit vector `direction`.
LineCrossing crossCells(const mesh::PolyMesh& mesh, const Vec3& point, const Vec3& direction);

}  // namespace numels::functions
