#include "Hydrostatics.hpp"

#include "OwnedFaces.hpp"
#include "fields/FieldStore.hpp"
#include "fields/PatchSelection.hpp"
#include "mesh/Hydrostatics.hpp"
#include "mesh/PolyMesh.hpp"
#include "motion/MeshPlacement.hpp"
#include "registry/Registrar.hpp"

#include <cmath>

namespace numels::functions {

namespace {

// Whether the mesh is a half domain: a symmetry patch with all its faces on y = 0.
bool hasSymmetryPlaneAtYZero(const mesh::PolyMesh& mesh) {
    const auto& Cf = mesh.geometry().Cf;
    const auto& Sf = mesh.geometry().Sf;
    bool found = false, all = true;
    for (const auto& patch : mesh.patches()) {
        if (patch.type != mesh::PatchType::symmetry) continue;
        for (Index f = patch.start; f < patch.start + patch.size; ++f) {
            found = true;
            const double size = std::sqrt(Sf[f].norm());
            if (std::abs(Cf[f].y()) > 1e-9 * size + 1e-12 || std::abs(Sf[f].normalized().y()) < 1 - 1e-9) all = false;
        }
    }
    const auto& comm = mesh.communicator();
    return comm.max(found ? 1.0 : 0.0) > 0 && comm.min(all ? 1.0 : 0.0) > 0;
}

}  // namespace

ParamSpec Hydrostatics::parameters() {
    ParamSpec s = algorithm::functionParameters();
    s.required("patches", ParamType::stringList, "", "the hull's patches: names or regular expressions")
        .optional("mirror", ParamType::boolean, "",
                  "mirror the hull about y = 0 (default: when the mesh's symmetry patches lie on y = 0, "
                  "as the hull mesher's half domain)")
        .optional("centreOfGravity", ParamType::vector, "m", "G in mesh coordinates: adds GM_T and GM_L");
    return s;
}

Hydrostatics::Hydrostatics(const algorithm::FunctionContext& context, const Dict& dict)
    : mesh_(context.mesh), store_(context.fields),
      patches_(fields::selectPatches(context.mesh, dict, "patches", wholePatchSizes(context.mesh))),
      mirror_(dict.has("mirror") ? dict.get<bool>("mirror") : hasSymmetryPlaneAtYZero(context.mesh)),
      file_(context.outputDir / "history" / (dict.get<std::string>("name") + ".csv")),
      resumeAfter_(context.resumeAfter) {
    if (dict.has("centreOfGravity")) centreOfGravity_ = dict.get<Vec3>("centreOfGravity");
    store_.gravity("the hydrostatics function (it needs the still-water level)");
}

void Hydrostatics::execute(double time, bool) {
    // The still-water plane up . x = h_ref, taken into mesh coordinates.
    const auto& gravity = store_.gravity("hydrostatics");
    const auto& placement = store_.placement();
    const Vec3 up = gravity.up();
    mesh::WaterPlane plane;
    plane.up = placement.toMeshVector(up);
    plane.point = placement.centre + placement.toMeshVector(up * gravity.referenceLevel - placement.state.position);
    const auto h = mesh::hullHydrostatics(mesh_, patches_, plane, mirror_);

    if (!history_) {
        std::vector<std::string> columns{"t [s]",         "volume [m3]",          "xB [m]",      "yB [m]",
                                         "zB [m]",        "wetted area [m2]",     "waterplane area [m2]",
                                         "xF [m]",        "yF [m]",               "KB [m]",      "BMt [m]",
                                         "BMl [m]"};
        if (centreOfGravity_) {
            columns.push_back("GMt [m]");
            columns.push_back("GMl [m]");
        }
        history_ = std::make_unique<MasterHistory>(mesh_.communicator(), file_, columns, resumeAfter_);
    }
    const Vec3& B = h.centreOfBuoyancy;
    std::vector<double> row{time,         h.volume, B.x(), B.y(), B.z(), h.wettedArea, h.waterplaneArea,
                            h.centreOfFlotation.x(), h.centreOfFlotation.y(), h.keelToBuoyancy,
                            h.transverseMetacentricRadius, h.longitudinalMetacentricRadius};
    if (centreOfGravity_) {
        // G above B along the plane's normal: GM = BM - BG.
        const double BG = (*centreOfGravity_ - B).dot(plane.up.normalized());
        row.push_back(h.transverseMetacentricRadius - BG);
        row.push_back(h.longitudinalMetacentricRadius - BG);
    }
    history_->row(row);
}

namespace {
const registry::Registrar<algorithm::FunctionObject, Hydrostatics> registerHydrostatics{
    "hydrostatics", "displaced volume, centre of buoyancy, waterplane, KB, BM (and GM) of a hull, every step "
                    "(output/history/<name>.csv)",
    Hydrostatics::parameters()};
}

}  // namespace numels::functions
