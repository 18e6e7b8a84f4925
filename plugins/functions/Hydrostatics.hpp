#pragma once
// hydrostatics: the hull's hydrostatics at its pose, every step, from the
// faces of its patches and the still-water plane (mesh/Hydrostatics.hpp):
// displaced volume, centre of buoyancy (mesh coordinates, which are the
// body's on a mesh that moves with it), wetted and waterplane areas, centre
// of flotation, KB, BM_T and BM_L, and with a centre of gravity the
// metacentric heights GM = KB + BM - KG. A half hull, whose mesh has a
// symmetry patch all on y = 0, is mirrored unless "mirror" says otherwise.
// One row a step in output/history/<name>.csv. With a mass (and the
// water's density) it also finds, once, the free-floating position of the
// hull as meshed (mesh/FloatingEquilibrium.hpp): sinkage, trim and heel in
// output/<name>/equilibrium.csv.
//   {"type": "hydrostatics", "name": "hull", "patches": ["hull"], "centreOfGravity": [0, 0, -0.05],
//    "mass": 177.4, "rho": 998.2}
#include "MasterHistory.hpp"
#include "Types.hpp"
#include "algorithm/FunctionObject.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

namespace numels::functions {

class Hydrostatics : public algorithm::FunctionObject {
public:
    Hydrostatics(const algorithm::FunctionContext& context, const Dict& dict);
    static ParamSpec parameters();
    void execute(double time, bool writeTime) override;

private:
    void writeEquilibrium() const;

    const mesh::PolyMesh& mesh_;
    const fields::FieldStore& store_;
    std::vector<Index> patches_;
    bool mirror_;
    std::optional<Vec3> centreOfGravity_;
    std::optional<double> mass_;
    double rho_ = 0;
    std::filesystem::path equilibriumFile_;
    std::filesystem::path file_;
    std::optional<double> resumeAfter_;
    std::unique_ptr<MasterHistory> history_;
};

}  // namespace numels::functions
