#include "SurfaceFieldValue.hpp"

#include "OwnedFaces.hpp"
#include "dictionary/Suggest.hpp"
#include "fields/CellField.hpp"
#include "fields/FieldStore.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"
#include "registry/Registrar.hpp"

namespace numels::functions {

ParamSpec SurfaceFieldValue::parameters() {
    ParamSpec s = algorithm::functionParameters();
    s.required("patches", ParamType::stringList, "", "patches to integrate over")
        .optional("fields", ParamType::stringList, nlohmann::json::array(), "",
                  "fields whose area-weighted mean is written (besides the volume flux)");
    return s;
}

SurfaceFieldValue::SurfaceFieldValue(const algorithm::FunctionContext& context, const Dict& dict)
    : mesh_(context.mesh), store_(context.fields), fields_(dict.get<std::vector<std::string>>("fields")),
      file_(context.outputDir / "history" / (dict.get<std::string>("name") + ".csv")),
      resumeAfter_(context.resumeAfter) {
    // A local mesh's patches are the whole mesh's, some maybe without faces
    // on this rank, and the halo patch, which is no user's.
    const std::vector<Index> sizes = wholePatchSizes(mesh_);
    std::vector<std::string> names;
    for (const auto& patch : mesh_.patches())
        if (patch.type != mesh::PatchType::halo) names.push_back(patch.name);
    for (const auto& name : dict.get<std::vector<std::string>>("patches")) {
        const Index p = mesh_.findPatch(name);
        if (p < 0 || mesh_.patches()[p].type == mesh::PatchType::halo)
            dict.fail("no patch \"" + name + "\" in the mesh;" + dictionary::didYouMean(name, names) +
                          "\n  patches: " + dictionary::joinNames(names),
                      "patches");
        if (sizes[p] == 0) dict.fail("patch \"" + name + "\" has no faces", "patches");
        patches_.push_back(p);
    }
    if (patches_.empty()) dict.fail("expected at least one patch", "patches");
    if (!store_.hasFaceScalar("phi")) dict.fail("this run has no face flux phi");
    for (const auto& f : fields_)
        if (!store_.hasScalar(f) && !store_.hasVector(f))
            dict.fail("this run has no field \"" + f + "\";" + dictionary::didYouMean(f, store_.cellFieldNames()) +
                          "\n  fields of this run: " + dictionary::joinNames(store_.cellFieldNames()),
                      "fields");
}

void SurfaceFieldValue::execute(double time, bool) {
    if (!history_) {  // opened on first use, so that `numels check` writes nothing
        std::vector<std::string> columns{"t [s]"};
        for (Index p : patches_) {
            const std::string& patch = mesh_.patches()[p].name;
            columns.push_back(patch + " flux [m3/s]");
            for (const auto& f : fields_) {
                if (store_.hasVector(f))
                    for (const char* k : {"_x", "_y", "_z"}) columns.push_back(patch + " " + f + k);
                else
                    columns.push_back(patch + " " + f);
            }
        }
        history_ = std::make_unique<MasterHistory>(mesh_.communicator(), file_, columns, resumeAfter_);
    }
    const auto& g = mesh_.geometry();
    const auto& phi = store_.faceScalar("phi");
    // Per patch: its flux, its area, then each field's area-weighted sum
    // (vectors by component), over the faces this rank counts.
    std::vector<double> sums;
    for (Index p : patches_) {
        const auto& patch = mesh_.patches()[p];
        double flux = 0, area = 0;
        for (Index f = patch.start; f < patch.start + patch.size; ++f) {
            if (!ownsFace(mesh_, f)) continue;
            flux += phi[f];
            area += g.magSf[f];
        }
        sums.insert(sums.end(), {flux, area});
        for (const auto& name : fields_) {
            if (store_.hasVector(name)) {
                const auto& field = store_.vector(name);
                Vec3 sum = Vec3::Zero();
                for (Index f = patch.start; f < patch.start + patch.size; ++f)
                    if (ownsFace(mesh_, f)) sum += g.magSf[f] * field.boundaryFaceValue(f);
                sums.insert(sums.end(), {sum[0], sum[1], sum[2]});
            } else {
                const auto& field = store_.scalar(name);
                double sum = 0;
                for (Index f = patch.start; f < patch.start + patch.size; ++f)
                    if (ownsFace(mesh_, f)) sum += g.magSf[f] * field.boundaryFaceValue(f);
                sums.push_back(sum);
            }
        }
    }
    mesh_.communicator().sum(sums);
    std::vector<double> row{time};
    auto next = sums.begin();
    for (std::size_t p = 0; p < patches_.size(); ++p) {
        row.push_back(*next++);
        const double area = *next++;
        for (const auto& name : fields_)
            for (int k = 0; k < (store_.hasVector(name) ? 3 : 1); ++k) row.push_back(*next++ / area);
    }
    history_->row(row);
}

namespace {
const registry::Registrar<algorithm::FunctionObject, SurfaceFieldValue> registerSurfaceFieldValue{
    "surfaceFieldValue", "volume flux and area-weighted means over patches, every step (output/history/<name>.csv)",
    SurfaceFieldValue::parameters()};
}

}  // namespace numels::functions
