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
std::string whyNothing(const mesh::PolyMesh& mesh, const mesh::Patch& patch, Index size) {
    if (patch.type == mesh::PatchType::empty) return "is empty (the unsolved direction of a 2-D mesh)";
    for (const auto& pair : mesh.cyclic().pairs)
        if (patch.name == pair.first || patch.name == pair.second)
            return "is joined to \"" + (patch.name == pair.first ? pair.second : pair.first) +
                   "\" by mesh.cyclic: its faces are interior";
    if (size == 0) return "has no faces";
    return "";
}

}  // namespace

std::vector<Index> selectPatches(const mesh::PolyMesh& mesh, const Dict& dict, const std::string& key) {
    std::vector<Index> sizes;
    for (const auto& patch : mesh.patches()) sizes.push_back(patch.size);
    return selectPatches(mesh, dict, key, sizes);
}

std::vector<Index> selectPatches(const mesh::PolyMesh& mesh, const Dict& dict, const std::string& key,
                                 std::span<const Index> patchSizes) {
    const auto& patches = mesh.patches();
    auto isHalo = [&](std::size_t q) { return patches[q].type == mesh::PatchType::halo; };
    std::vector<std::string> names;
    for (std::size_t q = 0; q < patches.size(); ++q)
        if (!isHalo(q)) names.push_back(patches[q].name);
    std::vector<bool> chosen(patches.size(), false);
    for (const auto& entry : dict.get<std::vector<std::string>>(key)) {
        const Index p = mesh.findPatch(entry);
        if (p >= 0 && !isHalo(static_cast<std::size_t>(p))) {
            const std::string why = whyNothing(mesh, patches[p], patchSizes[p]);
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
        for (std::size_t q = 0; q < patches.size(); ++q) {
            const auto& patch = patches[q];
            if (isHalo(q) || !std::regex_match(patch.name, *pattern) || !whyNothing(mesh, patch, patchSizes[q]).empty())
                continue;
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
