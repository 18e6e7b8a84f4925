#pragma once
// A structured block given by its grid points and, per side face, the
// patch it belongs to: what a mesh generator (the hull mesher) fills in
// before BlockAssembly joins its blocks.
//
//   PointBlock block({ni, nj, nk}, "the hull mesher's grid");
//   block.at(i, j, k) = x;                        // every grid point
//   block.setFacePatch(2, f, "hull");             // face f of side y-
#include "StructuredBlock.hpp"

#include <string>
#include <vector>

namespace numels::mesh {

class PointBlock : public StructuredBlock {
public:
    PointBlock(std::array<Index, 3> cells, std::string where);

    Vec3& at(Index i, Index j, Index k) { return points_[pointIndex(i, j, k)]; }
    Vec3 point(Index i, Index j, Index k) const override { return points_[pointIndex(i, j, k)]; }

    void setFacePatch(int side, Index f, const std::string& patch);
    const std::string& facePatch(int side, Index f) const override;
    std::string whereBlock() const override { return where_; }

private:
    std::vector<Vec3> points_;
    std::vector<std::string> patchNames_;                  ///< the names used, once each
    std::array<std::vector<int>, nSides> facePatch_;       ///< per side face: index into patchNames_, -1 none
    std::string where_;
};

}  // namespace numels::mesh
