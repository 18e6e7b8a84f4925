#include "SurfaceFieldValue.hpp"

#include "dictionary/Suggest.hpp"
#include "fields/CellField.hpp"
#include "fields/FieldStore.hpp"
#include "mesh/PolyMesh.hpp"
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
    for (const auto& name : dict.get<std::vector<std::string>>("patches")) {
        const Index p = mesh_.findPatch(name);
        if (p < 0)
            dict.fail("no patch \"" + name + "\" in the mesh;" + dictionary::didYouMean(name, mesh_.patchNames()) +
                          "\n  patches: " + dictionary::joinNames(mesh_.patchNames()),
                      "patches");
        if (mesh_.patches()[p].size == 0) dict.fail("patch \"" + name + "\" has no faces", "patches");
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
        history_ = std::make_unique<io::CsvHistory>(file_, columns, resumeAfter_);
    }
    const auto& g = mesh_.geometry();
    const auto& phi = store_.faceScalar("phi");
    std::vector<double> row{time};
    for (Index p : patches_) {
        const auto& patch = mesh_.patches()[p];
        double flux = 0, area = 0;
        for (Index f = patch.start; f < patch.start + patch.size; ++f) {
            flux += phi[f];
            area += g.magSf[f];
        }
        row.push_back(flux);
        for (const auto& name : fields_) {
            if (store_.hasVector(name)) {
                const auto& field = store_.vector(name);
                Vec3 sum = Vec3::Zero();
                for (Index f = patch.start; f < patch.start + patch.size; ++f) sum += g.magSf[f] * field.boundaryFaceValue(f);
                for (int k = 0; k < 3; ++k) row.push_back(sum[k] / area);
            } else {
                const auto& field = store_.scalar(name);
                double sum = 0;
                for (Index f = patch.start; f < patch.start + patch.size; ++f) sum += g.magSf[f] * field.boundaryFaceValue(f);
                row.push_back(sum / area);
            }
        }
    }
    history_->row(row);
}

namespace {
const registry::Registrar<algorithm::FunctionObject, SurfaceFieldValue> registerSurfaceFieldValue{
    "surfaceFieldValue", "volume flux and area-weighted means over patches, every step (output/history/<name>.csv)",
    SurfaceFieldValue::parameters()};
}

}  // namespace numels::functions
