#pragma once
// Patches named in case.json by name or by regular expression, the one rule
// for every key that names patches (the boundary section, function objects):
// a plain word is a patch name; a word with a regular-expression character
// (".*Wall", "(left|right)") is a pattern that must match whole patch names,
// as OpenFOAM's patch keys do. An exact patch name wins over patterns.
//   "patches": ["hull", "(port|starboard)Fin"]
#include "Export.hpp"
#include "Types.hpp"
#include "dictionary/Dict.hpp"

#include <optional>
#include <span>
#include <regex>
#include <string>
#include <vector>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::fields {

/// The regular expression of `text`, or none if it is a plain name; an
/// invalid expression fails at `where` (its key `key`).
NUMELS_API std::optional<std::regex> patchPattern(const std::string& text, const Dict& where, const std::string& key);

/// The patches the list `key` of `dict` names, in mesh order, each once.
/// A name that is no patch fails with "did you mean"; a pattern must match at
/// least one patch. Patterns leave out patches without faces and `empty`
/// ones (the unsolved direction of a 2-D mesh); naming one of those is an
/// error, as it carries nothing.
NUMELS_API std::vector<Index> selectPatches(const mesh::PolyMesh& mesh, const Dict& dict, const std::string& key);
/// The same by the faces each patch has in `patchSizes` (one per patch): on a
/// distributed run's local mesh the whole mesh's sizes, so that every rank
/// selects alike though a patch may have no faces on one. The `halo` patch
/// of a local mesh is never named nor matched (a whole mesh has none).
NUMELS_API std::vector<Index> selectPatches(const mesh::PolyMesh& mesh, const Dict& dict, const std::string& key,
                                            std::span<const Index> patchSizes);

}  // namespace numels::fields
