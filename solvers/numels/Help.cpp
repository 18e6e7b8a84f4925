#include "Help.hpp"

#include "registry/PluginManifest.hpp"

namespace numels::cli {

namespace {

constexpr const char* setOption =
    "  --set KEY=VALUE   override one entry of case.json (also --set=KEY=VALUE; repeat for more).\n"
    "                    KEY is a key path: names joined by dots, indices as .0 or [0]\n"
    "                    (time.endTime, mesh.blocks[0].cells). VALUE is JSON: 0.5 (not .5),\n"
    "                    true, [64,64,1], {\"type\":\"CICSAM\"}, \"text\"; a bare word is a string.\n";

constexpr const char* runHelp =
    "usage: numels run CASE [--set KEY=VALUE]... [--restart] [--threads N]\n"
    "Run a case: read and check CASE/case.json (or the .json file given), build the\n"
    "mesh, solve to time.endTime and write CASE/output/.\n"
    "options:\n"
    "%SET%"
    "  --restart         continue from CASE/checkpoint (same results as an uninterrupted run)\n"
    "  --threads N       run the cell and face loops on N threads (OpenMP; default 1, also\n"
    "                    --threads=N). The results are the same for every N, to the bit;\n"
    "                    the log's header says how many ran. Threads wait passively\n"
    "                    (OMP_WAIT_POLICY=passive) unless OMP_WAIT_POLICY is set: spinning\n"
    "                    threads are far slower on a machine that runs other work\n"
    "  --help            this text\n"
    "exit status:\n"
    "  0  the run finished\n"
    "  2  bad input (case.json, --set, the mesh, a plugin): one message on stderr\n"
    "  3  the run stopped (non-finite values, a linear solver that failed): the message says when\n"
    "  130, 143  stopped by SIGINT (Ctrl-C) or SIGTERM after the step under way: fields, a\n"
    "     checkpoint and whole history rows written; --restart continues it\n"
    "Every key that needs no mesh is checked before the mesh is built; a fresh run (no --restart)\n"
    "removes the earlier run's CASE/output and CASE/checkpoint first and says so in the log.\n";

constexpr const char* checkHelp =
    "usage: numels check CASE [--set KEY=VALUE]... [--ranks N]\n"
    "Check a case without solving: read CASE/case.json, load its plugins, validate every\n"
    "name and key, build the mesh and print its quality, set up the solver.\n"
    "options:\n"
    "%SET%"
    "  --ranks N         also decompose the mesh for N ranks (case key decomposition, default\n"
    "                    metis) and show each rank's cells, ghost cells and neighbours\n"
    "  --help            this text\n"
    "exit status:\n"
    "  0  the case is fine (\"Case OK\")\n"
    "  2  bad input (case.json, --set, the mesh, a plugin): one message on stderr\n"
    "  (3, a run that stopped, comes only from numels run)\n";

constexpr const char* meshHelp =
    "usage: numels mesh CASE [--set KEY=VALUE]...\n"
    "Build the case's mesh, print its quality (as numels check) and write it without solving:\n"
    "  CASE/output/mesh/mesh.vtu     the cells, with their volume and largest face\n"
    "                                non-orthogonality [deg], for ParaView\n"
    "  CASE/output/mesh/PATCH.stl    every boundary patch as a surface (a hull's), its\n"
    "                                normals into the domain (out of a body); not empty ones\n"
    "options:\n"
    "%SET%"
    "  --help            this text\n"
    "exit status:\n"
    "  0  written\n"
    "  2  bad input (case.json, --set, the mesh): one message on stderr\n";

constexpr const char* listHelp =
    "usage: numels list [FAMILY [NAME]]\n"
    "List the plugins that are loaded (the built-in folder, then NUMELS_PLUGIN_PATH):\n"
    "  numels list                every family and its names\n"
    "  numels list FAMILY         the names of one family, a summary each and its library\n"
    "  numels list FAMILY NAME    one plugin's parameters: key, type, default, unit, meaning,\n"
    "                             and how case.json writes it\n"
    "  numels list SECTION        a section's keys: case, time, output, and for each solver\n"
    "                             mode physics, schemes, solvers\n"
    "FAMILY may be the case key that names its plugins: functions, solvers, mesh, physics, ...\n"
    "options:\n"
    "  --help            this text\n"
    "exit status:\n"
    "  0  listed\n"
    "  2  an unknown family or name (the message lists the valid ones), or a plugin that failed to load\n"
    "  (3, a run that stopped, comes only from numels run)\n";

std::string withSetOption(std::string text) {
    const std::string tag = "%SET%";
    const auto at = text.find(tag);
    if (at != std::string::npos) text.replace(at, tag.size(), setOption);
    return text;
}

}  // namespace

std::string versionText() {
    const std::string revision = NUMELS_GIT_REVISION;
    return std::string("numels ") + NUMELS_VERSION + " (git " + (revision.empty() ? "unknown" : revision) +
           "), plugin ABI " + std::to_string(pluginAbiVersion) + "\n";
}

std::string commandHelp(const std::string& command) {
    if (command == "run") return withSetOption(runHelp);
    if (command == "check") return withSetOption(checkHelp);
    if (command == "mesh") return withSetOption(meshHelp);
    if (command == "list") return listHelp;
    return "";
}

}  // namespace numels::cli
