#pragma once
// A structured block of hexahedra: ni x nj x nk cells on (ni+1)(nj+1)(nk+1)
// grid points, numbered i fastest, then j, then k. Its six sides x-, x+, y-,
// y+, z-, z+ are those of the i, j, k directions (not the global axes). The
// `block` source's boxes (HexBlock) and the `hull` mesher's grids are such
// blocks; BlockAssembly joins several into one mesh.
#include "Types.hpp"

#include <array>
#include <string>

namespace numels::mesh {

class StructuredBlock {
public:
    static constexpr int nSides = 6;
    /// "x-", "x+", "y-", "y+", "z-", "z+" (the order of the sides everywhere).
    static const std::array<std::string, nSides>& sideNames();

    virtual ~StructuredBlock() = default;

    Index ni() const { return n_[0]; }
    Index nj() const { return n_[1]; }
    Index nk() const { return n_[2]; }
    Index nCells() const { return n_[0] * n_[1] * n_[2]; }
    Index nPoints() const { return (n_[0] + 1) * (n_[1] + 1) * (n_[2] + 1); }

    /// Block-local numbering, i fastest, then j, then k.
    Index pointIndex(Index i, Index j, Index k) const { return i + (n_[0] + 1) * (j + (n_[1] + 1) * k); }
    Index cellIndex(Index i, Index j, Index k) const { return i + n_[0] * (j + n_[1] * k); }

    /// Position of grid point (i, j, k).
    virtual Vec3 point(Index i, Index j, Index k) const = 0;
    /// Patch of face `f` (0 .. nSideFaces-1) of a side where it is on the
    /// boundary; "" where the side meets another block.
    virtual const std::string& facePatch(int side, Index f) const = 0;
    /// What errors call the block ("case.json: mesh.blocks[0]").
    virtual std::string whereBlock() const = 0;
    /// What errors call the place its sides are named ("case.json: mesh.blocks[0].patches").
    virtual std::string whereSides() const { return whereBlock(); }

    /// The four corner points (local numbering) of a side of cell (i, j, k),
    /// ordered so that the area vector points out of the cell (in a right-handed block).
    std::array<Index, 4> cellSide(Index i, Index j, Index k, int side) const;
    /// Number of cell faces on a block side.
    Index nSideFaces(int side) const { return nCells() / n_[side / 2]; }
    /// Cell (i, j, k) of face `f` (0 .. nSideFaces-1) on a block side: the
    /// lower in-plane direction runs fastest.
    std::array<Index, 3> sideCell(int side, Index f) const;

protected:
    std::array<Index, 3> n_{};
};

}  // namespace numels::mesh
