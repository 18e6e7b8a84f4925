#pragma once
// hull: a boundary-fitted hexahedral grid around a hull, made from a few
// numbers (HullGridLayout.hpp draws its lines). Half domain y >= 0 with the
// centre plane a symmetry patch, or the full domain (halfDomain false: the
// half and its mirror image); the hull's sides run up through the domain
// top (keep `air` above the highest crest and spray). Sizes are in metres,
// the domain in hull lengths; `refinement` scales every cell count but the
// wall-normal first cell (set it for the y+ the wall model needs).
//
//   "mesh": {"type": "hull",
//     "hull": {"name": "hull", "form": {"type": "wigley", "length": 4, "beam": 0.4, "draft": 0.25}},
//     "domain": {"ahead": 1, "behind": 2, "side": 1, "depth": 1, "air": 0.15},
//     "cellsAlongHull": 40, "bandHeight": 0.08, "bandCells": 12, "firstCellHeight": 0.004}
//
// Patches: the hull (walls, by its name: NAME for a form of one part, the
// Wigley's; NAMEBottom, NAMESide and NAMETransom for the parts of a barge;
// "NAME.*" in case.json takes them all), inlet (ahead of the bow, x+),
// outlet (behind the stern, x-), side, bottom, top, symmetry (half domain). The grid is
// checked as it is made: no cell inside out, non-orthogonality within
// maxNonOrthogonality; else an input error with the figures.
#include "mesh/HullForm.hpp"
#include "mesh/MeshSource.hpp"

#include <memory>
#include <string>

namespace numels::mesh {

class HullMesh : public MeshSource {
public:
    HullMesh(const MeshSourceContext& context, const Dict& dict);
    static ParamSpec parameters();
    std::unique_ptr<PolyMesh> build() const override;

private:
    std::unique_ptr<HullForm> form_;
    std::string hullPatch_;
    double ahead_, behind_, side_, depth_, air_;  // hull lengths
    Index cellsAlongHull_, bandCells_;
    double bandHeight_, firstCellHeight_, growth_, nearCellSize_, refinedWidth_, farCellSize_, refinement_;
    double maxNonOrthogonality_;
    bool halfDomain_ = true;
    std::string where_;
};

}  // namespace numels::mesh
