#include "HullGridLayout.hpp"

#include "GradedNodes.hpp"

#include <algorithm>
#include <functional>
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

HullGridLayout::HullGridLayout(const HullGridSizes& g, double keel, std::vector<double> knuckles) {
    grid = g.grid;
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
    // Below the band, graded down from it to each knuckle in turn and on to
    // the keel: the knuckles are nodes, and each piece between them (a
    // bilge's quarter circle) has at least cellsBetweenKnuckles cells.
    std::sort(knuckles.begin(), knuckles.end(), std::greater<>());
    std::vector<double> below{-g.bandHeight};
    double size = bandCell * g.growth;
    for (double stop : knuckles) {
        if (!(stop < below.back() && stop > keel)) continue;
        auto piece = gradedNodes(below.back(), stop, size, g.growth, g.nearCellSize);
        if (static_cast<Index>(piece.size()) - 1 < g.cellsBetweenKnuckles) {
            piece.resize(g.cellsBetweenKnuckles + 1);
            for (Index n = 0; n <= g.cellsBetweenKnuckles; ++n)
                piece[n] = below.back() + (stop - below.back()) * double(n) / double(g.cellsBetweenKnuckles);
        }
        size = std::min(g.nearCellSize, std::abs(piece.back() - piece[piece.size() - 2]) * g.growth);
        below.insert(below.end(), piece.begin() + 1, piece.end());
    }
    const auto last = gradedNodes(below.back(), keel, size, g.growth, g.nearCellSize);
    below.insert(below.end(), last.begin() + 1, last.end());
    std::reverse(below.begin(), below.end());
    if (g.grid == SectionGrid::cGrid && below.size() < 3) below = {keel, 0.5 * (keel - g.bandHeight), -g.bandHeight};
    s = below;
    bandFrom = static_cast<Index>(s.size()) - 1;
    for (Index k = 1; k <= g.bandCells; ++k) s.push_back(-g.bandHeight + bandCell * double(k));
    s.back() = g.bandHeight;
    append(s, gradedNodes(g.bandHeight, zTop, bandCell * g.growth, g.growth, g.farCellSize));

    // H-grid: the symmetry plane under the keel, from the bottom up. (A
    // C-grid's inner boundary starts at the keel.)
    const double keelZ = -g.draft;
    std::vector<double> under{keelZ};
    if (grid == SectionGrid::hGrid) {
        under = gradedNodes(keelZ, zBottom, (s[1] - s[0]) * g.growth, g.growth, g.farCellSize);
        std::reverse(under.begin(), under.end());
    }
    for (double z : under) belowKeel.push_back(grid == SectionGrid::hGrid ? (z - zBottom) / (keelZ - zBottom) : 1.0);
    belowKeel.front() = grid == SectionGrid::hGrid ? 0.0 : 1.0;
    belowKeel.back() = 1.0;

    // Out from the hull: the reference line is the waterline amidships.
    const double reference = ySide - g.halfBeam;
    std::vector<double> outward = gradedNodes(0, g.refinedWidth, g.firstCellHeight, g.growth, g.nearCellSize);
    append(outward, gradedNodes(g.refinedWidth, reference, outward.back() - outward[outward.size() - 2], g.growth,
                                g.farCellSize));
    eta = normalised(outward);

    if (grid == SectionGrid::hGrid) {
        // Every line ends on the side: at its own height in the layers (s =
        // z there). Below them the line from the keel descends as keelSlope
        // says (towards the hull's normal there, so it bends less as it
        // leaves), the contour's lines above it fan up to the layers, and the
        // lines under the keel are pressed towards the bottom to make room.
        const double keelEnd =
            std::max(keelZ - g.keelSlope * (ySide - g.halfBeam), zBottom + 0.25 * (keelZ - zBottom));
        for (double f : belowKeel) outer.emplace_back(ySide, zBottom + f * (keelEnd - zBottom));
        for (std::size_t k = 1; k < s.size(); ++k)
            outer.emplace_back(ySide, s[k] >= -g.bandHeight ? s[k]
                                                            : keelEnd + (s[k] - keel) / (-g.bandHeight - keel) *
                                                                            (-g.bandHeight - keelEnd));
        return;
    }
    // C-grid: the layered nodes end on the side at their own heights; the
    // nodes below them spread over the bottom and the side's lower part in
    // the contour's proportions, with the domain's bottom corner on a node.
    outer.resize(s.size());
    for (Index k = bandFrom; k < static_cast<Index>(s.size()); ++k) outer[k] = {ySide, s[k]};
    const double lowest = s[bandFrom];
    const double cornerShare = ySide / (ySide + (lowest - zBottom));
    std::vector<double> tau(bandFrom + 1);
    for (Index k = 0; k <= bandFrom; ++k) tau[k] = (s[k] - s[0]) / (lowest - s[0]);
    Index corner = 1;
    for (Index k = 1; k < bandFrom; ++k)
        if (std::abs(tau[k] - cornerShare) < std::abs(tau[corner] - cornerShare)) corner = k;
    bottomFaces = corner;
    for (Index k = 0; k <= corner; ++k) outer[k] = {ySide * tau[k] / tau[corner], zBottom};
    for (Index k = corner; k <= bandFrom; ++k)
        outer[k] = {ySide, zBottom + (lowest - zBottom) * (tau[k] - tau[corner]) / (1 - tau[corner])};
}

}  // namespace numels::mesh
