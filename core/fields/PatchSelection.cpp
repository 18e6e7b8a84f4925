#include "fields/PatchSelection.hpp"

#include "dictionary/Suggest.hpp"
#include "mesh/PolyMesh.hpp"

#include <algorithm>

namespace numels::fields {

std::optional<std::regex> patchPattern(const std::string& text, const Dict& where, const std::string& key) {
    if (text.find_first_of(".*+?[](|)^$\\") == std::string::npos) return std::nullopt;
    try {
        return std::regex(text, std::regex::ECMAScript);
    } catch (const std::regex_error& e) {
        where.fail("\"" + text + "\" is neither a patch nor a valid regular expression (" + e.what() + ")", key);
    }
}

namespace {

// Why a patch carries no load, or "" if it carries one.
std::string whyNothing(const mesh::PolyMesh& mesh, const mesh::Patch& patch) {
    if (patch.type == mesh::PatchType::empty) return "is empty (the unsolved direction of a 2-D mesh)";
    for (const auto& pair : mesh.cyclic().pairs)
        if (patch.name == pair.first || patch.name == pair.second)
            return "is joined to \"" + (patch.name == pair.first ? pair.second : pair.first) +
                   "\" by mesh.cyclic: its faces are interior";
    if (patch.size == 0) return "has no faces";
    return "";
}

}  // namespace

std::vector<Index> selectPatches(const mesh::PolyMesh& mesh, const Dict& dict, const std::string& key) {
    const auto names = mesh.patchNames();
    std::vector<bool> chosen(mesh.patches().size(), false);
    for (const auto& entry : dict.get<std::vector<std::string>>(key)) {
        const Index p = mesh.findPatch(entry);
        if (p >= 0) {
            const std::string why = whyNothing(mesh, mesh.patches()[p]);
            if (!why.empty()) dict.fail("patch \"" + entry + "\" " + why, key);
            chosen[p] = true;
            continue;
        }
        const auto pattern = patchPattern(entry, dict, key);
        if (!pattern)
            dict.fail("no patch \"" + entry + "\" in the mesh;" + dictionary::didYouMean(entry, names) +
                          "\n  patches: " + dictionary::joinNames(names),
                      key);
        bool matched = false;
        for (std::size_t q = 0; q < mesh.patches().size(); ++q) {
            const auto& patch = mesh.patches()[q];
            if (!std::regex_match(patch.name, *pattern) || !whyNothing(mesh, patch).empty()) continue;
            chosen[q] = matched = true;
        }
        if (!matched)
            dict.fail("the pattern \"" + entry + "\" matches no patch with faces\n  patches: " +
                          dictionary::joinNames(names),
                      key);
    }
    std::vector<Index> selected;
    for (std::size_t q = 0; q < chosen.size(); ++q)
        if (chosen[q]) selected.push_back(static_cast<Index>(q));
    if (selected.empty()) dict.fail("expected at least one patch", key);
    return selected;
}

}  // namespace numels::fields
