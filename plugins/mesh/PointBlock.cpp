#include "PointBlock.hpp"

#include <algorithm>

namespace numels::mesh {

PointBlock::PointBlock(std::array<Index, 3> cells, std::string where) : where_(std::move(where)) {
    n_ = cells;
    points_.assign(nPoints(), Vec3::Zero());
    for (int s = 0; s < nSides; ++s) facePatch_[s].assign(nSideFaces(s), -1);
}

void PointBlock::setFacePatch(int side, Index f, const std::string& patch) {
    auto found = std::find(patchNames_.begin(), patchNames_.end(), patch);
    if (found == patchNames_.end()) found = patchNames_.insert(patchNames_.end(), patch);
    facePatch_[side][f] = static_cast<int>(found - patchNames_.begin());
}

const std::string& PointBlock::facePatch(int side, Index f) const {
    static const std::string none;
    const int p = facePatch_[side][f];
    return p < 0 ? none : patchNames_[p];
}

}  // namespace numels::mesh
