#pragma once
// A structured block's mirror image in the plane y = 0: the hull mesher's
// full domain is its half domain and this image of each of its blocks. The
// mirror turns a block inside out, so the image runs its j index the other
// way round (point (i, j, k) is the original's (i, nj - j, k) with y
// negated), which keeps it right-handed; its y- and y+ sides are the
// original's y+ and y-. The original must leave its faces on y = 0 without
// a patch: BlockAssembly joins them to their images as internal faces.
#include "StructuredBlock.hpp"

#include <string>

namespace numels::mesh {

class MirroredBlock : public StructuredBlock {
public:
    /// `original` must outlive the image.
    explicit MirroredBlock(const StructuredBlock& original);

    Vec3 point(Index i, Index j, Index k) const override;
    const std::string& facePatch(int side, Index f) const override;
    std::string whereBlock() const override { return original_.whereBlock() + ", mirrored in y = 0"; }

private:
    const StructuredBlock& original_;
};

}  // namespace numels::mesh
