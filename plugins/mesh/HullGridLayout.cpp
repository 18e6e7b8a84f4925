#include "HullGridLayout.hpp"

#include "GradedNodes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace numels::mesh {

namespace {

// Hull stations: a blend of uniform and sine spacing, so the cells at the
// ends are about half as long as amidships (bow and stern flows are finer).
constexpr double uniformShare = 0.6;

std::vector<double> hullStations(double length, Index n) {
    std::vector<double> x(n + 1);
    for (Index k = 0; k <= n; ++k) {
        const double t = -1.0 + 2.0 * double(k) / double(n);
        x[k] = 0.5 * length * (uniformShare * t + (1 - uniformShare) * std::sin(0.5 * std::numbers::pi * t));
    }
    x.front() = -0.5 * length;
    x.back() = 0.5 * length;
    return x;
}

// a followed by b without b's first node (they share it).
void append(std::vector<double>& a, const std::vector<double>& b) { a.insert(a.end(), b.begin() + 1, b.end()); }

}  // namespace

HullGridLayout::HullGridLayout(const HullGridSizes& g, double keel) {
    ySide = g.side;
    zBottom = -g.depth;
    zTop = g.air;

    // Stations: behind the stern, along the hull, ahead of the bow.
    const std::vector<double> hull = hullStations(g.length, g.cellsAlongHull);
    const double endCell = hull[1] - hull[0];
    std::vector<double> behind = gradedNodes(hull.front(), hull.front() - g.behind, endCell * g.growth, g.growth,
                                             g.farCellSize);
    std::reverse(behind.begin(), behind.end());
    x = behind;
    sternStation = static_cast<Index>(x.size()) - 1;
    append(x, hull);
    bowStation = static_cast<Index>(x.size()) - 1;
    append(x, gradedNodes(hull.back(), hull.back() + g.ahead, endCell * g.growth, g.growth, g.farCellSize));

    // Contour: keel up to the band, the band in equal layers, then up to the top.
    const double bandCell = 2 * g.bandHeight / double(g.bandCells);
    std::vector<double> below = gradedNodes(-g.bandHeight, keel, bandCell * g.growth, g.growth, g.nearCellSize);
    std::reverse(below.begin(), below.end());
    s = below;
    bandFrom = static_cast<Index>(s.size()) - 1;
    for (Index k = 1; k <= g.bandCells; ++k) s.push_back(-g.bandHeight + bandCell * double(k));
    s.back() = g.bandHeight;
    append(s, gradedNodes(g.bandHeight, zTop, bandCell * g.growth, g.growth, g.farCellSize));

    // The symmetry plane under the keel, from the bottom up.
    const double keelZ = -g.draft;
    std::vector<double> under = gradedNodes(keelZ, zBottom, (s[1] - s[0]) * g.growth, g.growth, g.farCellSize);
    std::reverse(under.begin(), under.end());
    for (double z : under) belowKeel.push_back((z - zBottom) / (keelZ - zBottom));
    belowKeel.front() = 0.0;
    belowKeel.back() = 1.0;

    // Out from the hull: the reference line is the waterline amidships.
    const double reference = ySide - g.halfBeam;
    std::vector<double> outward = gradedNodes(0, g.refinedWidth, g.firstCellHeight, g.growth, g.nearCellSize);
    append(outward, gradedNodes(g.refinedWidth, reference, outward.back() - outward[outward.size() - 2], g.growth,
                                g.farCellSize));
    eta = normalised(outward);

    // Where every line ends on the side: at its own height in the layers (s =
    // z there). Below them the line from the keel descends as keelSlope says
    // (towards the hull's normal there, so it bends less as it leaves), the
    // contour's lines above it fan up to the layers, and the lines under
    // the keel are pressed towards the bottom to make room.
    const double keelEnd = std::max(keelZ - g.keelSlope * (ySide - g.halfBeam), zBottom + 0.25 * (keelZ - zBottom));
    for (double f : belowKeel) sideZ.push_back(zBottom + f * (keelEnd - zBottom));
    for (std::size_t k = 1; k < s.size(); ++k)
        sideZ.push_back(s[k] >= -g.bandHeight
                            ? s[k]
                            : keelEnd + (s[k] - keel) / (-g.bandHeight - keel) * (-g.bandHeight - keelEnd));
}

}  // namespace numels::mesh
