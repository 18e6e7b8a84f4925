#pragma once
// Loads plugin shared objects: every libnumels_*.so in <exe>/../lib/numels/plugins/,
// then the case's "plugins". A library that fails to load (dlerror quoted),
// has no or a wrong manifest, registers nothing, or registers a name that
// another library already has, is an InputError, and whatever it registered is
// removed again (loading it once more repeats the error). Libraries stay
// loaded for the life of the process (never dlclose: registered code lives in them).
#include "Export.hpp"

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace numels::registry {

class NUMELS_API PluginLoader {
public:
    /// The built-in plugin folder relative to the running executable.
    static std::filesystem::path builtInFolder();
    /// Load every libnumels_*.so in a folder, sorted by name.
    void loadFolder(const std::filesystem::path& folder);
    /// Load the libnumels_*.so of each folder in a colon-separated list
    /// (NUMELS_PLUGIN_PATH); null or empty loads nothing; an entry that does
    /// not exist or is a file is an error saying so.
    void loadSearchPath(const char* folders);
    /// Load one library (absolute, or relative to `base`).
    void load(const std::filesystem::path& library, const std::filesystem::path& base = {});
    const std::vector<std::string>& loaded() const { return loaded_; }

private:
    std::vector<std::string> loaded_;
    std::set<std::filesystem::path> seen_;
    std::map<std::filesystem::path, std::string> rejected_;  ///< and the error it gave
};

}  // namespace numels::registry
