#pragma once
// A case: a folder with one case.json (DESIGN.md §5). Reads it, applies the
// command line's --set overrides, checks the top-level sections, loads the
// case's own plugins and builds the mesh.
#include "Export.hpp"
#include "dictionary/Dict.hpp"
#include "mesh/PolyMesh.hpp"
#include "registry/PluginLoader.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace numels::algorithm {

class NUMELS_API Case {
public:
    /// `path` is the case folder (or its case.json).
    Case(const std::filesystem::path& path, const std::vector<std::string>& overrides, registry::PluginLoader& loader);

    const Dict& dict() const { return dict_; }
    const std::filesystem::path& dir() const { return dir_; }
    /// A section, or an empty object when the case leaves it out.
    Dict section(const std::string& name) const;
    /// The sections only twoPhase solves ("bodies", "wave", "zones"): in a
    /// case of another mode, each is an input error naming the one that does.
    void rejectTwoPhaseSections(const std::string& modeName) const;
    std::unique_ptr<mesh::PolyMesh> buildMesh() const;

    /// The top-level keys of case.json.
    static ParamSpec sections();

private:
    std::filesystem::path dir_;
    Dict dict_;
};

}  // namespace numels::algorithm
