#include "registry/PluginLoader.hpp"

#include "InputError.hpp"
#include "registry/Catalogue.hpp"
#include "registry/PluginManifest.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <climits>

namespace numels::registry {

std::filesystem::path PluginLoader::builtInFolder() {
    char buffer[PATH_MAX];
    const ssize_t n = readlink("/proc/self/exe", buffer, sizeof(buffer) - 1);
    if (n <= 0) throw InputError("cannot locate the numels executable (/proc/self/exe)");
    buffer[n] = '\0';
    return std::filesystem::path(buffer).parent_path().parent_path() / NUMELS_PLUGIN_SUBDIR;
}

void PluginLoader::loadFolder(const std::filesystem::path& folder) {
    if (!std::filesystem::is_directory(folder))
        throw InputError("plugin folder " + folder.string() + " does not exist (is numels installed completely?)");
    std::vector<std::filesystem::path> libraries;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        const auto name = entry.path().filename().string();
        if (name.rfind("libnumels_", 0) == 0 && entry.path().extension() == ".so") libraries.push_back(entry.path());
    }
    std::sort(libraries.begin(), libraries.end());
    for (const auto& l : libraries) load(l);
}

void PluginLoader::loadSearchPath(const char* folders) {
    if (!folders) return;
    const std::string list = folders;
    std::size_t begin = 0;
    while (begin <= list.size()) {
        const std::size_t end = std::min(list.find(':', begin), list.size());
        if (end > begin) {
            const std::filesystem::path folder = list.substr(begin, end - begin);
            std::error_code ec;
            const auto status = std::filesystem::status(folder, ec);
            if (!std::filesystem::exists(status))
                throw InputError("NUMELS_PLUGIN_PATH: " + folder.string() + " does not exist (the list is \"" + list +
                                 "\", folders separated by \":\")");
            if (!std::filesystem::is_directory(status))
                throw InputError("NUMELS_PLUGIN_PATH: " + folder.string() +
                                 " is a file, not a folder (NUMELS_PLUGIN_PATH lists folders of libnumels_*.so; "
                                 "load a single library with \"plugins\" in case.json)");
            loadFolder(folder);
        }
        begin = end + 1;
    }
}

void PluginLoader::load(const std::filesystem::path& library, const std::filesystem::path& base) {
    std::filesystem::path path = library.is_absolute() || base.empty() ? library : base / library;
    if (!std::filesystem::exists(path)) throw InputError("plugin " + path.string() + ": no such file");
    path = std::filesystem::canonical(path);
    if (const auto it = rejected_.find(path); it != rejected_.end()) throw InputError(it->second);
    if (seen_.count(path)) return;

    // A rejected library leaves no entries behind: its registrars have run by
    // the time it can be checked, so what it added is taken back.
    Catalogue& catalogue = Catalogue::instance();
    const std::size_t before = catalogue.journal().size();
    auto reject = [&](const std::string& why) {
        catalogue.rollback(before);
        const std::string message = "plugin " + path.string() + ": " + why;
        rejected_.emplace(path, message);
        throw InputError(message);
    };
    catalogue.setCurrentLibrary(path.filename().string());
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    catalogue.setCurrentLibrary("(linked in)");
    if (!handle) reject(std::string("cannot load: ") + dlerror());

    using ManifestFn = const PluginManifest* (*)();
    auto manifestFn = reinterpret_cast<ManifestFn>(dlsym(handle, "numels_plugin_manifest_v1"));
    if (!manifestFn) reject("not a numels plugin (no numels_plugin_manifest_v1; build it with numels_add_plugin)");
    const PluginManifest* manifest = manifestFn();
    if (!manifest) reject("its numels_plugin_manifest_v1() returns no manifest");
    if (manifest->abiVersion != pluginAbiVersion)
        reject("built for plugin ABI " + std::to_string(manifest->abiVersion) + ", this numels has ABI " +
               std::to_string(pluginAbiVersion) + "; rebuild the plugin");

    const auto& journal = catalogue.journal();
    if (journal.size() == before) reject("registers nothing");
    for (std::size_t i = before; i < journal.size(); ++i) {
        const Registration& r = journal[i];
        if (!r.duplicateOf.empty())
            reject(r.family + " \"" + r.name + "\" is registered twice: by " + r.duplicateOf + " and by " + r.library);
    }
    seen_.insert(path);
    loaded_.push_back(path.string());
}

}  // namespace numels::registry
