#pragma once
// One command-line override, `--set KEY=VALUE` (DESIGN.md §5), parsed before
// it touches the dictionary. KEY is a key path: names joined by dots, array
// indices as `.0` or `[0]` (`mesh.blocks.0.cells`, `mesh.blocks[0].cells`).
// VALUE is JSON; a bare word (CICSAM) is taken as a string. A malformed key
// (`time..endTime`, `mesh.blocks[0]cells`, a trailing dot, an empty key) or a
// number JSON does not accept (`.5`, `-.5`, `+1`, `1.`) is an InputError that
// quotes the whole argument:
//   --set time.deltaT=.5: VALUE .5 is not JSON; write 0.5
//
//   const Override o = parseOverride("mesh.blocks[0].cells=[8,8,1]");
//   // o.parts: mesh, blocks, [0], cells; o.value: [8,8,1]
#include "Export.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace numels::dictionary {

struct OverridePart {
    std::string name;      ///< a key, or the digits of an index
    bool bracket = false;  ///< written as [N]: must index an array
};

struct Override {
    std::string assignment;  ///< the argument as given, KEY=VALUE
    std::vector<OverridePart> parts;
    nlohmann::json value;
};

/// Parses KEY=VALUE; errors start with "--set KEY=VALUE: ".
NUMELS_API Override parseOverride(const std::string& assignment);

/// The JSON spelling of a number JSON rejects (".5" -> "0.5", "-.5" -> "-0.5",
/// "+1" -> "1", "1." -> "1.0", "007" -> "7"), or "" if `text` is no such number.
NUMELS_API std::string jsonNumberSpelling(const std::string& text);

}  // namespace numels::dictionary
