#pragma once
// What `numels --version` and `numels COMMAND --help` print (DESIGN.md §6).
#include <string>

namespace numels::cli {

/// "numels 0.1.0 (git 6836644), plugin ABI 1"
std::string versionText();
/// The usage, options and exit codes of one command; "" for an unknown command.
std::string commandHelp(const std::string& command);

}  // namespace numels::cli
