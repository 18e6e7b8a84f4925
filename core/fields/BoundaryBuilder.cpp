#include "fields/BoundaryBuilder.hpp"

#include "dictionary/Suggest.hpp"
#include "fields/PatchSelection.hpp"

#include <algorithm>
#include <optional>
#include <regex>
#include "mesh/PolyMesh.hpp"

namespace numels::fields {

std::optional<Dict> conditionFor(const Dict& boundary, const std::string& patch, const std::string& field) {
    // An exact patch name wins over patterns; a patch two patterns give the
    // same field to is ambiguous, whatever their order.
    if (boundary.has(patch) && boundary.sub(patch).has(field)) return boundary.sub(patch).sub(field);
    std::optional<Dict> found;
    std::string first;
    for (const auto& key : boundary.keys()) {
        const auto pattern = patchPattern(key, boundary, key);
        if (!pattern || !std::regex_match(patch, *pattern) || !boundary.sub(key).has(field)) continue;
        if (found)
            boundary.fail("patch \"" + patch + "\" matches both \"" + first + "\" and \"" + key + "\" for field \"" +
                          field + "\"; give it by name or make the patterns exclusive");
        found = boundary.sub(key).sub(field);
        first = key;
    }
    return found;
}

void checkBoundarySection(const Dict& boundary, const mesh::PolyMesh& mesh, const std::vector<std::string>& fieldNames) {
    if (!boundary.isObject()) boundary.fail("expected an object of patches, found " + Dict::show(boundary.json()));
    for (const auto& patchName : boundary.keys()) {
        const Index p = mesh.findPatch(patchName);
        for (const auto& pair : mesh.cyclic().pairs)
            if (patchName == pair.first || patchName == pair.second)
                boundary.fail("patch \"" + patchName + "\" is joined to \"" +
                                  (patchName == pair.first ? pair.second : pair.first) +
                                  "\" by mesh.cyclic: the pair is interior now and takes no condition",
                              patchName);
        if (p < 0) {
            if (const auto pattern = patchPattern(patchName, boundary, patchName)) {
                const auto names = mesh.patchNames();
                if (std::none_of(names.begin(), names.end(), [&](const auto& n) { return std::regex_match(n, *pattern); }))
                    boundary.fail("the pattern \"" + patchName + "\" matches no patch\n  patches: " +
                                  dictionary::joinNames(names));
            } else {
                boundary.fail("no patch \"" + patchName + "\" in the mesh;" +
                              dictionary::didYouMean(patchName, mesh.patchNames()) +
                              "\n  patches: " + dictionary::joinNames(mesh.patchNames()));
            }
        }
        const Dict patchDict = boundary.sub(patchName);
        if (!patchDict.isObject()) patchDict.fail("expected an object of field conditions, found " + Dict::show(patchDict.json()));
        for (const auto& fieldName : patchDict.keys())
            if (std::find(fieldNames.begin(), fieldNames.end(), fieldName) == fieldNames.end())
                patchDict.fail("unknown field \"" + fieldName + "\";" + dictionary::didYouMean(fieldName, fieldNames) +
                               "\n  fields of this run: " + dictionary::joinNames(fieldNames));
    }
    // Every missing condition at once, not one per run.
    std::vector<std::string> missing;
    for (const auto& patch : mesh.patches()) {
        if (patch.type == mesh::PatchType::empty || patch.type == mesh::PatchType::symmetry ||
            patch.type == mesh::PatchType::halo)
            continue;
        const bool joined = std::any_of(mesh.cyclic().pairs.begin(), mesh.cyclic().pairs.end(), [&](const auto& pair) {
            return patch.name == pair.first || patch.name == pair.second;
        });
        if (joined) continue;
        for (const auto& fieldName : fieldNames)
            if (!conditionFor(boundary, patch.name, fieldName))
                missing.push_back("field \"" + fieldName + "\" on patch \"" + patch.name + "\"");
    }
    if (!missing.empty()) {
        std::string all;
        for (const auto& m : missing) all += "\n  missing condition for " + m;
        boundary.fail(std::to_string(missing.size()) + " missing boundary condition" + (missing.size() > 1 ? "s" : "") +
                      " (every patch needs one per field; empty and symmetry patches set theirs):" + all);
    }
}

template <class T> void buildBoundary(CellField<T>& field, const Dict& boundary, const FieldStore& store) {
    const mesh::PolyMesh& mesh = field.mesh();
    using Reg = registry::Registry<PatchField<T>>;
    for (Index p = 0; p < static_cast<Index>(mesh.patches().size()); ++p) {
        const auto& patch = mesh.patches()[p];
        const PatchContext context{mesh, p, field.name(), store};
        if (patch.type == mesh::PatchType::halo) {
            // No owned cell sees these faces (parallel/MeshPartition.hpp).
            field.setBoundary(p, Reg::instance().create(
                                     context, Dict::fromJson("zeroGradient", boundary.file(), boundary.path(patch.name))));
            continue;
        }
        const std::optional<Dict> given = conditionFor(boundary, patch.name, field.name());
        if (patch.type == mesh::PatchType::empty || patch.type == mesh::PatchType::symmetry) {
            const std::string implied = mesh::toString(patch.type);
            if (given) {
                const Dict& d = *given;
                if (registry::typeOf(d, "boundary condition") != implied)
                    d.fail("patch \"" + patch.name + "\" is of type " + implied + ", so " + field.name() +
                           " must be \"" + implied + "\" there (or left out)");
            }
            field.setBoundary(p, Reg::instance().create(
                                     context, Dict::fromJson(implied, boundary.file(), boundary.path(patch.name))));
            continue;
        }
        if (!given)
            boundary.fail("missing condition for field \"" + field.name() + "\" on patch \"" + patch.name +
                          "\" (every patch needs one; empty and symmetry patches set theirs)",
                          patch.name);
        field.setBoundary(p, Reg::instance().create(context, *given));
    }
}

template NUMELS_API void buildBoundary<double>(CellField<double>&, const Dict&, const FieldStore&);
template NUMELS_API void buildBoundary<Vec3>(CellField<Vec3>&, const Dict&, const FieldStore&);

}  // namespace numels::fields
