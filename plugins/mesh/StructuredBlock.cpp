#include "StructuredBlock.hpp"

namespace numels::mesh {

namespace {

// Corners of a hexahedral cell (offsets in i, j, k) in the vertex order of a block.
constexpr int cornerOffset[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                    {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
// Corners of each side, counter-clockwise seen from outside the cell (OpenFOAM's hex model).
constexpr int sideCorners[StructuredBlock::nSides][4] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4},
                                                         {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};

}  // namespace

const std::array<std::string, StructuredBlock::nSides>& StructuredBlock::sideNames() {
    static const std::array<std::string, nSides> names{"x-", "x+", "y-", "y+", "z-", "z+"};
    return names;
}

std::array<Index, 4> StructuredBlock::cellSide(Index i, Index j, Index k, int side) const {
    std::array<Index, 4> out{};
    for (int c = 0; c < 4; ++c) {
        const int* o = cornerOffset[sideCorners[side][c]];
        out[c] = pointIndex(i + o[0], j + o[1], k + o[2]);
    }
    return out;
}

std::array<Index, 3> StructuredBlock::sideCell(int side, Index f) const {
    const int normal = side / 2;
    const Index fixed = side % 2 == 0 ? 0 : n_[normal] - 1;
    const int a = normal == 0 ? 1 : 0, b = normal == 2 ? 1 : 2;
    std::array<Index, 3> ijk{};
    ijk[normal] = fixed;
    ijk[a] = f % n_[a];
    ijk[b] = f / n_[a];
    return ijk;
}

}  // namespace numels::mesh
