#pragma once
// The block that fills a transom's section beyond it (behind a stern's,
// ahead of a bow's) in the hull mesher's C-grid. In each station's
// section it is the region the hull's contour bounds with the symmetry
// plane and the domain top, gridded as a quadrilateral whose corners are
// the keel, the chine (where the bottom meets the side), the top of the
// side and the top of the centre plane: its lower side meets the main
// block's contour faces along the bottom, its outer side those along the
// side, so the two share every point. Inside, transfinite interpolation,
// with the nodes on the centre plane at the heights of the side's from the
// band's lower edge up and the bottom's shape faded out below it: the
// layers stay flat across the section.
#include "HullGridLayout.hpp"
#include "PointBlock.hpp"
#include "mesh/HullForm.hpp"

#include <string>

namespace numels::mesh {

/// Stations first .. last (grid indices, first < last); the face at station
/// `transom` (first or last) is the hull's, the other end's `endPatch`, the
/// centre plane's `centrePlanePatch` ("" in a full domain).
PointBlock transomBlock(const HullForm& form, const HullGridLayout& layout, Index first, Index last, Index transom,
                        const std::string& hullPatch, const std::string& endPatch,
                        const std::string& centrePlanePatch, const std::string& where);

}  // namespace numels::mesh
