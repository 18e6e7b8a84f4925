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
#include "StructuredBlock.hpp"
#include "dictionary/Dict.hpp"

#include <array>
#include <string>
#include <vector>

namespace numels::mesh {

class HexBlock : public StructuredBlock {
public:
    /// The keys of one block dictionary.
    static ParamSpec parameters();

    /// Reads a block from its dictionary (validated here); coordinates are multiplied by `scale`.
    /// `refinement` multiplies the cell counts (rounded; one cell stays one).
    HexBlock(const Dict& dict, double scale, double refinement = 1.0);

    const std::array<Vec3, 8>& vertices() const { return vertices_; }
    Vec3 point(Index i, Index j, Index k) const override;

    /// Patch name of a side, "" if the block names none.
    const std::string& patch(int side) const { return patches_[side]; }
    const std::string& facePatch(int side, Index) const override { return patches_[side]; }
    /// "case.json: mesh.blocks[0]".
    std::string whereBlock() const override { return whereBlock_; }
    /// "case.json: mesh.blocks[0].patches".
    std::string whereSides() const override { return where_; }

private:
    std::array<Vec3, 8> vertices_;
    std::array<std::vector<double>, 3> lambda_;  ///< graded parameter 0..1 per direction
    std::array<std::string, nSides> patches_;
    std::string where_, whereBlock_;
};

}  // namespace numels::mesh
