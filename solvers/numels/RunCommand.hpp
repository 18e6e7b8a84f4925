#pragma once
// `numels run` and `numels check`: build the case, then solve or only report.
#include "algorithm/Case.hpp"
#include "mesh/PolyMesh.hpp"
#include "registry/PluginLoader.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace numels::cli {

struct CaseArguments {
    std::filesystem::path casePath;
    std::vector<std::string> overrides;
    bool restart = false;  ///< run: continue from CASE/checkpoint
    int ranks = 0;         ///< check: also report the decomposition for this many ranks (0: no)
    int threads = 1;       ///< run: threads of the cell and face loops (--threads N)
    std::string commandLine;  ///< as typed, for the log's header
};

/// The case's mesh, its names checked first; an InputError if its quality
/// report has errors. `print`: the report goes to stdout.
std::unique_ptr<mesh::PolyMesh> checkedMesh(const algorithm::Case& c, bool print);

int checkCommand(const CaseArguments& args, registry::PluginLoader& loader);
int runCommand(const CaseArguments& args, registry::PluginLoader& loader);

}  // namespace numels::cli
