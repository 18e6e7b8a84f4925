#include "Hydrostatics.hpp"

#include "OwnedFaces.hpp"
#include "fields/FieldStore.hpp"
#include "fields/PatchSelection.hpp"
#include "io/AtomicFile.hpp"
#include "mesh/FloatingEquilibrium.hpp"
#include "mesh/Hydrostatics.hpp"
#include "mesh/PolyMesh.hpp"
#include "motion/MeshPlacement.hpp"
#include "registry/Registrar.hpp"

#include <cmath>
#include <iomanip>

namespace numels::functions {

namespace {

// Whether the mesh is a half domain: a symmetry patch with all its faces on
// y = 0 (other symmetry patches, a tank's bottom or side, may lie elsewhere).
bool hasSymmetryPlaneAtYZero(const mesh::PolyMesh& mesh) {
    const auto& Cf = mesh.geometry().Cf;
    const auto& Sf = mesh.geometry().Sf;
    const auto& comm = mesh.communicator();
    for (const auto& patch : mesh.patches()) {
        if (patch.type != mesh::PatchType::symmetry) continue;
        bool onPlane = true;
        for (Index f = patch.start; f < patch.start + patch.size; ++f) {
            const double size = std::sqrt(Sf[f].norm());
            if (std::abs(Cf[f].y()) > 1e-9 * size + 1e-12 || std::abs(Sf[f].normalized().y()) < 1 - 1e-9)
                onPlane = false;
        }
        // Every rank decides alike; a rank without faces of the patch does not object.
        const bool any = comm.max(patch.size > 0 ? 1.0 : 0.0) > 0;
        if (any && comm.min(onPlane ? 1.0 : 0.0) > 0) return true;
    }
    return false;
}

}  // namespace

ParamSpec Hydrostatics::parameters() {
    ParamSpec s = algorithm::functionParameters();
    s.required("patches", ParamType::stringList, "", "the hull's patches: names or regular expressions")
        .optional("mirror", ParamType::boolean, "",
                  "mirror the hull about y = 0 (default: when the mesh's symmetry patches lie on y = 0, "
                  "as the hull mesher's half domain)")
        .optional("centreOfGravity", ParamType::vector, "m", "G in mesh coordinates: adds GM_T and GM_L")
        .optional("mass", ParamType::number, "kg",
                  "the whole hull's mass (with centreOfGravity and rho; a mirrored half hull's is twice the body's "
                  "of a half domain): its free-floating position, once, in output/<name>/equilibrium.csv")
        .optional("rho", ParamType::number, "kg/m3", "the water's density, for the floating position");
    return s;
}

Hydrostatics::Hydrostatics(const algorithm::FunctionContext& context, const Dict& dict)
    : mesh_(context.mesh), store_(context.fields),
      patches_(fields::selectPatches(context.mesh, dict, "patches", wholePatchSizes(context.mesh))),
      mirror_(dict.has("mirror") ? dict.get<bool>("mirror") : hasSymmetryPlaneAtYZero(context.mesh)),
      file_(context.outputDir / "history" / (dict.get<std::string>("name") + ".csv")),
      resumeAfter_(context.resumeAfter) {
    if (dict.has("centreOfGravity")) centreOfGravity_ = dict.get<Vec3>("centreOfGravity");
    if (dict.has("mass")) {
        if (!centreOfGravity_ || !dict.has("rho"))
            dict.fail("a mass needs \"centreOfGravity\" and \"rho\" (the water's density) beside it, "
                      "for the floating position",
                      "mass");
        mass_ = dict.get<double>("mass");
        rho_ = dict.get<double>("rho");
        if (!(rho_ > 0)) dict.fail("expected a positive density, found " + Dict::show(dict.json().at("rho")), "rho");
        equilibriumFile_ = context.outputDir / dict.get<std::string>("name") / "equilibrium.csv";
    }
    store_.gravity("the hydrostatics function (it needs the still-water level)");
}

void Hydrostatics::writeEquilibrium() const {
    const auto eq = mesh::floatingEquilibrium(mesh_, patches_, mirror_, *mass_, *centreOfGravity_, rho_);
    if (!mesh_.communicator().master()) return;
    std::filesystem::create_directories(equilibriumFile_.parent_path());
    io::AtomicFile out(equilibriumFile_);
    auto& s = out.stream();
    s << std::setprecision(12);
    s << "mass [kg],sinkage [m],trim [deg],heel [deg],volume [m3],xB [m],yB [m],zB [m],iterations\n";
    const Vec3& B = eq.hydrostatics.centreOfBuoyancy;
    s << *mass_ << ',' << eq.sinkage << ',' << eq.trimDegrees << ',' << eq.heelDegrees << ','
      << eq.hydrostatics.volume << ',' << B.x() << ',' << B.y() << ',' << B.z() << ',' << eq.iterations << '\n';
    out.commit();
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
        if (mass_) writeEquilibrium();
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
