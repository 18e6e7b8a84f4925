#pragma once
// One block of the `block` mesh source: a hexahedron (a box, or 8 vertices
// with a trilinear map) cut into ni x nj x nk cells, graded as blockMesh's
// simpleGrading, with a patch name (or none, for a side shared with another
// block) on each of its six sides x-, x+, y-, y+, z-, z+ (the i, j, k
// directions of the block, not the global axes).
//
//   {"min": [0, 0, 0], "max": [1, 1, 0.01], "cells": [64, 64, 1], "grading": [4, 1, 1],
//    "patches": {"x-": "inlet", "x+": "outlet", "z-": "frontAndBack", "z+": "frontAndBack"}}
//   {"vertices": [[0,0,0], [1,0,0], [1,1,0], [0,1,0], [0,0,1], [1,0,1], [1,1,1], [0,1,1]],
//    "cells": [8, 8, 8]}
//
// Vertices 0-3 run counter-clockwise seen from above (+k), 4-7 are above
// them; i runs 0->1, j 0->3, k 0->4. Vertices in the other order give an
// inverted block: it is built as given, with negative volumes, which
// `numels check` reports.
#include "Types.hpp"
#include "dictionary/Dict.hpp"

#include <array>
#include <string>
#include <vector>

namespace numels::mesh {

class HexBlock {
public:
    static constexpr int nSides = 6;
    /// "x-", "x+", "y-", "y+", "z-", "z+" (the order of the sides everywhere).
    static const std::array<std::string, nSides>& sideNames();
    /// The keys of one block dictionary.
    static ParamSpec parameters();

    /// Reads a block from its dictionary (validated here); coordinates are multiplied by `scale`.
    /// `refinement` multiplies the cell counts (rounded; one cell stays one).
    HexBlock(const Dict& dict, double scale, double refinement = 1.0);

    Index ni() const { return n_[0]; }
    Index nj() const { return n_[1]; }
    Index nk() const { return n_[2]; }
    Index nCells() const { return n_[0] * n_[1] * n_[2]; }
    Index nPoints() const { return (n_[0] + 1) * (n_[1] + 1) * (n_[2] + 1); }
    const std::array<Vec3, 8>& vertices() const { return vertices_; }

    /// Block-local numbering, i fastest, then j, then k.
    Index pointIndex(Index i, Index j, Index k) const { return i + (n_[0] + 1) * (j + (n_[1] + 1) * k); }
    Index cellIndex(Index i, Index j, Index k) const { return i + n_[0] * (j + n_[1] * k); }
    /// Position of grid point (i, j, k).
    Vec3 point(Index i, Index j, Index k) const;

    /// The four corner points (local numbering) of a side of cell (i, j, k),
    /// ordered so that the area vector points out of the cell (in a right-handed block).
    std::array<Index, 4> cellSide(Index i, Index j, Index k, int side) const;
    /// Number of cell faces on a block side.
    Index nSideFaces(int side) const;
    /// Cell (i, j, k) of face `f` (0 .. nSideFaces-1) on a block side.
    std::array<Index, 3> sideCell(int side, Index f) const;

    /// Patch name of a side, "" if the block names none.
    const std::string& patch(int side) const { return patches_[side]; }
    /// "case.json: mesh.blocks[0].patches", to locate errors about the sides.
    const std::string& where() const { return where_; }
    /// "case.json: mesh.blocks[0]".
    const std::string& whereBlock() const { return whereBlock_; }

private:
    std::array<Vec3, 8> vertices_;
    std::array<Index, 3> n_{};
    std::array<std::vector<double>, 3> lambda_;  ///< graded parameter 0..1 per direction
    std::array<std::string, nSides> patches_;
    std::string where_, whereBlock_;
};

}  // namespace numels::mesh
