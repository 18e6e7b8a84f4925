#include "Commands.hpp"

#include "Help.hpp"
#include "ListCommand.hpp"
#include "MeshCommand.hpp"
#include "RunCommand.hpp"

#include "InputError.hpp"
#include "registry/PluginLoader.hpp"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace numels::cli {

namespace {

constexpr const char* usage =
    "usage:\n"
    "  numels run CASE [--set KEY=VALUE]... [--restart] [--threads N]\n"
    "                                          run a case (VALUE is JSON; KEY like mesh.blocks.0.cells);\n"
    "                                          --restart continues from CASE/checkpoint;\n"
    "                                          --threads N runs the loops on N threads (default 1)\n"
    "  numels check CASE [--set KEY=VALUE]... [--ranks N]\n"
    "                                          read and validate everything, print mesh quality; solve nothing;\n"
    "                                          --ranks N also shows the decomposition for N ranks\n"
    "  numels mesh CASE [--set KEY=VALUE]...   build the mesh, print its quality, write it (VTU) and its\n"
    "                                          boundary patches (STL) to CASE/output/mesh; solve nothing\n"
    "  numels list [FAMILY [NAME]]             plugin families, their names, a plugin's parameters\n"
    "  numels list SECTION                     a section's keys (case, time, output, physics, schemes, solvers)\n"
    "  numels COMMAND --help                   a command's options and exit status\n"
    "  numels --version                        the version and git revision\n"
    "Plugins: the built-in folder, then every folder in NUMELS_PLUGIN_PATH (colon-separated),\n"
    "then the case's \"plugins\".\n";

// --threads N: a whole number of at least 1; anything else is an input error.
// The count of `--threads N` or `--ranks N`: a whole number from 1 to `most`.
int countArgument(const std::string& option, const std::string& what, const std::string& text, long most) {
    std::size_t used = 0;
    long n = 0;
    try {
        n = std::stol(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || n < 1 || n > most)
        throw InputError(option + ": expected a whole number of " + what + " >= 1 (e.g. " + option + " 2), found \"" +
                         text + "\"");
    return static_cast<int>(n);
}

CaseArguments parseCaseArguments(const std::vector<std::string>& args, const std::string& command) {
    CaseArguments a;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& s = args[i];
        if (s == "--set") {
            if (i + 1 >= args.size()) throw InputError("--set needs KEY=VALUE\n" + std::string(usage));
            a.overrides.push_back(args[++i]);
        } else if (s.rfind("--set=", 0) == 0) {
            a.overrides.push_back(s.substr(6));
        } else if (s == "--restart" && command == "run") {
            a.restart = true;
        } else if (s == "--ranks" && command == "check") {
            if (i + 1 >= args.size()) throw InputError("--ranks needs a number of ranks N >= 1\n" + std::string(usage));
            a.ranks = countArgument("--ranks", "ranks", args[++i], 1000000);
        } else if ((s == "--threads" || s.rfind("--threads=", 0) == 0) && command == "run") {
            if (s == "--threads" && i + 1 >= args.size())
                throw InputError("--threads needs a number of threads N >= 1\n" + std::string(usage));
            a.threads = countArgument("--threads", "threads", s == "--threads" ? args[++i] : s.substr(10), 4096);
        } else if (s.rfind("--", 0) == 0) {
            throw InputError("unknown option " + s + " for " + command + "\n" + usage);
        } else if (a.casePath.empty()) {
            a.casePath = s;
        } else {
            throw InputError("more than one case given (" + a.casePath.string() + " and " + s + ")\n" + usage);
        }
    }
    if (a.casePath.empty()) throw InputError(command + " needs a CASE folder\n" + usage);
    return a;
}

}  // namespace

int dispatch(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        std::cout << usage;
        return 1;
    }
    if (args[0] == "--version") {
        std::cout << versionText();
        return 0;
    }
    // numels --help | numels help [COMMAND] | numels COMMAND ... --help: before any plugin is loaded.
    const bool helpFirst = args[0] == "--help" || args[0] == "-h" || args[0] == "help";
    const std::string asked = helpFirst ? (args.size() > 1 ? args[1] : "") : args[0];
    const bool help = helpFirst || std::find(args.begin(), args.end(), "--help") != args.end() ||
                      std::find(args.begin(), args.end(), "-h") != args.end();
    if (help) {
        if (asked.empty()) {
            std::cout << usage;
            return 0;
        }
        const std::string text = commandHelp(asked);
        if (text.empty()) throw InputError("unknown command \"" + asked + "\"\n" + usage);
        std::cout << text;
        return 0;
    }
    const std::string command = args[0];
    args.erase(args.begin());

    registry::PluginLoader loader;
    loader.loadFolder(registry::PluginLoader::builtInFolder());
    loader.loadSearchPath(std::getenv("NUMELS_PLUGIN_PATH"));

    if (command == "list") return listCommand(args, std::cout);
    if (command == "check") return checkCommand(parseCaseArguments(args, command), loader);
    if (command == "mesh") return meshCommand(parseCaseArguments(args, command), loader);
    if (command == "run") {
        CaseArguments a = parseCaseArguments(args, command);
        for (int i = 0; i < argc; ++i) {
            if (i > 0) a.commandLine += ' ';
            a.commandLine += argv[i];
        }
        return runCommand(a, loader);
    }
    throw InputError("unknown command \"" + command + "\"\n" + usage);
}

}  // namespace numels::cli
