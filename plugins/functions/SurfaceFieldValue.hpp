#pragma once
// surfaceFieldValue: per time step and named patch, the volume flux through
// the patch (sum of the face fluxes, outward positive) and the area-weighted
// mean of fields over it, from their boundary face values (OpenFOAM's
// surfaceFieldValue with sum(phi) and areaAverage). One row a step in
// output/history/<name>.csv: "t [s]", then per patch "<patch> flux [m3/s]"
// and "<patch> <field>" (vectors by component). An inlet/outlet balance,
// a pressure drop, a mean outlet velocity. On a distributed run each rank
// sums the patch faces of its owned cells (OwnedFaces.hpp), the ranks' sums
// are added before the means are taken, and rank 0 writes the file.
//   {"type": "surfaceFieldValue", "name": "ends", "patches": ["inlet", "outlet"], "fields": ["p", "U"]}
#include "MasterHistory.hpp"
#include "Types.hpp"
#include "algorithm/FunctionObject.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace numels::functions {

class SurfaceFieldValue : public algorithm::FunctionObject {
public:
    SurfaceFieldValue(const algorithm::FunctionContext& context, const Dict& dict);
    static ParamSpec parameters();
    void execute(double time, bool writeTime) override;

private:
    const mesh::PolyMesh& mesh_;
    const fields::FieldStore& store_;
    std::vector<Index> patches_;
    std::vector<std::string> fields_;
    std::filesystem::path file_;
    std::optional<double> resumeAfter_;
    std::unique_ptr<MasterHistory> history_;
};

}  // namespace numels::functions
