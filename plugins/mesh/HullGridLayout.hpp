#pragma once
// Where the hull mesher's grid lines go (the numbers; HullMesh makes the points).
//
// The grid is one structured block swept along the hull: i runs along x
// (stations from the outlet behind the stern to the inlet ahead of the
// bow), k up each section's inner boundary, j out from there to the outer
// boundary. Two kinds of section grid:
//   H-grid (deep, narrow hulls with pointed ends: wigley): the inner
//     boundary is the symmetry plane y = 0 from the bottom to the keel, then
//     the contour up to the domain top; every line ends on the side.
//   C-grid (flat-bottomed hulls: barge): the inner boundary is
//     the contour alone; the line from the keel runs down the symmetry
//     plane, the bottom's lines end on the domain bottom, the side's on the
//     side, the domain's bottom corner on a node.
// Either way every line from the band's lower edge up ends at its own
// height on the side, so the grid is in horizontal layers where the free
// surface is. A line leaves the hull along the hull's normal and bends
// towards its outer node within a few node spacings (HullMesh). Beyond a
// pointed end the contour has no breadth: it lies on the symmetry plane;
// behind a transom a block of its own fills the section (HullMesh).
#include "Types.hpp"

#include <vector>

namespace numels::mesh {

enum class SectionGrid { hGrid, cGrid };

struct HullGridSizes {
    double length = 0, draft = 0, halfBeam = 0;  ///< of the hull [m]
    double ahead = 0, behind = 0, side = 0, depth = 0, air = 0;  ///< domain [m] from the bow, stern, centre plane, waterline
    Index cellsAlongHull = 0;
    double bandHeight = 0;       ///< half-height of the layered band about z = 0 [m]
    Index bandCells = 0;         ///< cells across the band's height
    double firstCellHeight = 0;  ///< wall-normal [m], at the waterline amidships
    double growth = 0;           ///< largest ratio of neighbouring cell sizes
    double nearCellSize = 0;     ///< cell size held within refinedWidth of the hull [m]
    double refinedWidth = 0;     ///< [m]
    double farCellSize = 0;      ///< [m]
    double keelSlope = 0;        ///< H-grid: how steeply the line from the keel descends to the side (tan)
    SectionGrid grid = SectionGrid::hGrid;
    Index cellsBetweenKnuckles = 1;  ///< the fewest cells on a piece of contour between knuckles
};

struct HullGridLayout {
    std::vector<double> x;      ///< stations, increasing; the hull's ends are stations
    Index sternStation = 0, bowStation = 0;
    /// Inner nodes below the keel, as fractions of the way from the bottom
    /// (0) up to the keel (1); the last is the keel, the contour's first node.
    std::vector<double> belowKeel;
    std::vector<double> s;      ///< contour coordinates, keel to domain top
    Index bandFrom = 0;         ///< s[bandFrom] is the band's lower edge
    std::vector<double> eta;    ///< 0 at the inner boundary to 1 at the outer one
    std::vector<Eigen::Vector2d> outer;  ///< (y, z) where every inner node's line ends (below keel, then contour)
    Index bottomFaces = 0;      ///< inner cells whose lines' outer faces are on the domain bottom (C-grid)
    SectionGrid grid = SectionGrid::hGrid;
    double ySide = 0, zBottom = 0, zTop = 0;

    /// Cells along the inner boundary: below the keel, then the contour (their
    /// nodes share the keel); the nodes are numbered 0 .. nInner().
    Index nInner() const { return static_cast<Index>(belowKeel.size() + s.size()) - 2; }
    /// The first contour node among the inner nodes (the keel).
    Index keelNode() const { return static_cast<Index>(belowKeel.size()) - 1; }

    /// `knuckles`: contour coordinates that must be nodes (HullForm::knuckles).
    HullGridLayout(const HullGridSizes& sizes, double keelCoordinate, std::vector<double> knuckles = {});
};

}  // namespace numels::mesh
