#include "MirroredBlock.hpp"

namespace numels::mesh {

MirroredBlock::MirroredBlock(const StructuredBlock& original) : original_(original) {
    n_ = {original.ni(), original.nj(), original.nk()};
}

Vec3 MirroredBlock::point(Index i, Index j, Index k) const {
    const Vec3 p = original_.point(i, nj() - j, k);
    return {p.x(), -p.y(), p.z()};
}

const std::string& MirroredBlock::facePatch(int side, Index f) const {
    // The original's face of the same place: j runs the other way.
    const Index ni = this->ni(), nj = this->nj();
    int originalSide = side;
    Index originalFace = f;
    switch (side / 2) {
        case 0: {  // x sides: f = j + nj k
            const Index j = f % nj, k = f / nj;
            originalFace = (nj - 1 - j) + nj * k;
            break;
        }
        case 1:  // y sides swap; f = i + ni k keeps
            originalSide = side ^ 1;
            break;
        default: {  // z sides: f = i + ni j
            const Index i = f % ni, j = f / ni;
            originalFace = i + ni * (nj - 1 - j);
            break;
        }
    }
    return original_.facePatch(originalSide, originalFace);
}

}  // namespace numels::mesh
