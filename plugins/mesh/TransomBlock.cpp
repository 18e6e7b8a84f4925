#include "TransomBlock.hpp"

#include "InputError.hpp"

#include <algorithm>
#include <cmath>

namespace numels::mesh {

namespace {
// The sides of the block that are on the boundary (StructuredBlock order); y+ and z- meet the main block.
constexpr int aft = 0, fore = 1, centrePlane = 2, topSide = 5;
}

PointBlock transomBlock(const HullForm& form, const HullGridLayout& layout, Index first, Index last, Index transom,
                        const std::string& hullPatch, const std::string& endPatch,
                        const std::string& centrePlanePatch, const std::string& where) {
    const auto& s = layout.s;
    const Index nk = static_cast<Index>(s.size()) - 1;
    // The chine: the contour node nearest the form's chine coordinate, below the band.
    Index chine = 1;
    for (Index k = 1; k < nk; ++k)
        if (std::abs(s[k] - form.chineCoordinate()) < std::abs(s[chine] - form.chineCoordinate())) chine = k;
    const Index nb = chine, ns = nk - chine, ni = last - first;
    PointBlock block({ni, nb, ns}, where);

    if (chine >= layout.bandFrom)
        throw InputError(where + ": the hull's chine (contour coordinate " + std::to_string(form.chineCoordinate()) +
                         ") is not below the band; lower bandHeight");
    // The keel's depth below the chine and the bottom's shape fade out of the
    // section by the band's lower edge: flat layers above.
    const double fadeTo = s[layout.bandFrom];
    for (Index i = 0; i <= ni; ++i) {
        const double x = layout.x[first + i];
        std::vector<Eigen::Vector2d> c(nk + 1);
        for (Index k = 0; k <= nk; ++k) c[k] = form.section(x, s[k]);
        const Eigen::Vector2d keel = c[0], corner = c[chine];
        // The bottom's nodes by their share of its length; the centre plane's
        // at the side's heights through the band, spread evenly below it.
        std::vector<double> along(nb + 1, 0.0);
        for (Index u = 1; u <= nb; ++u) along[u] = along[u - 1] + (c[u] - c[u - 1]).norm();
        for (double& a : along) a /= along[nb];
        for (Index v = 0; v <= ns; ++v) {
            const Eigen::Vector2d right = c[chine + v];
            const double z = right.y();
            const double fade = std::max(0.0, 1.0 - (z - corner.y()) / (fadeTo - corner.y()));
            const Eigen::Vector2d left(0.0, z - (corner.y() - keel.y()) * fade);
            // Transfinite interpolation: across between the centre plane and
            // the side, plus the bottom's departure from its chord.
            for (Index u = 0; u <= nb; ++u) {
                const double w = along[u];
                const Eigen::Vector2d chord = (1 - w) * keel + w * corner;
                const Eigen::Vector2d p = (1 - w) * left + w * right + fade * (c[u] - chord);
                block.at(i, u, v) = Vec3(x, p.x(), p.y());
            }
        }
    }
    for (Index f = 0; f < block.nSideFaces(centrePlane); ++f) block.setFacePatch(centrePlane, f, centrePlanePatch);
    for (Index f = 0; f < block.nSideFaces(topSide); ++f) block.setFacePatch(topSide, f, "top");
    const bool transomFirst = transom == first;
    for (Index f = 0; f < block.nSideFaces(aft); ++f) block.setFacePatch(aft, f, transomFirst ? hullPatch : endPatch);
    for (Index f = 0; f < block.nSideFaces(fore); ++f) block.setFacePatch(fore, f, transomFirst ? endPatch : hullPatch);
    return block;
}

}  // namespace numels::mesh
