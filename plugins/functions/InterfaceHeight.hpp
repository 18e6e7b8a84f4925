#pragma once
// interfaceHeight: wave gauges. For each gauge point, the vertical line
// through it (vertical: against gravity where the run has it, else the
// "direction" key, which also overrides gravity) is followed through the
// cells it crosses (LineCrossing.hpp), and the free-surface elevation is
//   h = up . x_bottom + integral of alpha dl,
// x_bottom the lowest point of the line in the mesh, alpha constant in each
// cell, and the line's length in each cell exact (from the cells'
// tetrahedra). Precision: where the line crosses columns of cells stacked
// along it (a block mesh with the line along a grid direction) a cut cell's
// alpha is the water's share of the line in it, and a flat surface reads
// exactly; a sloping one reads its height at the column's centre, i.e.
// averaged over the cells' width. On distorted cells the cut cell's volume
// share differs from the line's: measured within 0.12 of the cell size for
// interior points moved by up to 0.3 of the spacing. Spray or air below the
// surface lower h, and a solid the line crosses counts as air.
// One row a step in output/history/<name>.csv: "t [s]", "h@0 [m]", ...
// On a distributed run each rank integrates the lines over its owned cells,
// the ranks' integrals are added, and rank 0 writes the file.
//   {"type": "interfaceHeight", "name": "gauges", "points": [[0.5, 0, 0.005], [1.0, 0, 0.005]]}
#include "LineCrossing.hpp"
#include "MasterHistory.hpp"
#include "algorithm/FunctionObject.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace numels::functions {

class InterfaceHeight : public algorithm::FunctionObject {
public:
    InterfaceHeight(const algorithm::FunctionContext& context, const Dict& dict);
    static ParamSpec parameters();
    void execute(double time, bool writeTime) override;

private:
    const parallel::Communicator& communicator_;
    const fields::FieldStore& store_;
    std::string field_;
    std::vector<LineCrossing> gauges_;  ///< the lines in the owned cells
    std::vector<double> bottom_;  ///< up . x_bottom of each gauge [m]
    std::filesystem::path file_;
    std::optional<double> resumeAfter_;
    std::unique_ptr<MasterHistory> history_;
};

}  // namespace numels::functions
