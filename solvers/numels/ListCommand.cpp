#include "ListCommand.hpp"

#include "InputError.hpp"
#include "dictionary/Suggest.hpp"
#include "algorithm/Case.hpp"
#include "algorithm/RunOutput.hpp"
#include "registry/Catalogue.hpp"
#include "time/TimeControl.hpp"

#include <algorithm>
#include <iomanip>
#include <map>

namespace numels::cli {

namespace {

using registry::Catalogue;

void printParams(const registry::EntryInfo& e, std::ostream& out) {
    if (!e.params || e.params->params().empty()) {
        out << "  (no parameters)\n";
        return;
    }
    out << "  " << std::left << std::setw(22) << "key" << std::setw(18) << "type" << std::setw(22) << "default"
        << std::setw(8) << "unit" << "description\n";
    for (const auto& p : e.params->params()) {
        std::string def = p.required ? "(required)" : p.defaultValue ? p.defaultValue->dump() : "(optional)";
        std::string type = dictionary::describe(p.type);
        if (!p.choices.empty()) type = "one of";
        out << "  " << std::setw(22) << p.name << std::setw(18) << type << std::setw(22) << def << std::setw(8)
            << (p.unit.empty() ? "-" : p.unit) << p.description;
        if (!p.choices.empty()) out << " [" << dictionary::joinNames(p.choices) << "]";
        out << '\n';
    }
}

}  // namespace

int listCommand(const std::vector<std::string>& args, std::ostream& out) {
    const auto& families = Catalogue::instance().families();
    std::vector<std::string> familyNames;
    for (const auto& [name, f] : families) familyNames.push_back(name);

    if (args.empty()) {
        for (const auto& [name, family] : families) {
            out << name << ": " << family.description << '\n';
            for (const auto& [variant, lister] : family.variants) {
                std::vector<std::string> names;
                for (const auto& e : lister()) names.push_back(e.name);
                out << "  " << (variant.empty() ? "" : variant + ": ") << dictionary::joinNames(names) << '\n';
            }
        }
        out << "sections (numels list SECTION): case, output, time\n";
        return 0;
    }
    // A family is also found under the case.json key that names its plugins
    // (output.functions lists function objects, solvers.U a linearSolver, ...).
    static const std::map<std::string, std::string> keyNames{
        {"functions", "function"}, {"solvers", "linearSolver"}, {"mesh", "meshSource"},  {"velocity", "velocityField"},
        {"regions", "region"},     {"physics", "model"},        {"models", "model"},     {"displacement", "pointDisplacement"}};
    // Sections whose keys do not depend on the model are listed like a plugin's parameters.
    const std::map<std::string, std::pair<std::string, dictionary::ParamSpec>> sections{
        {"case", {"the top-level sections of case.json", algorithm::Case::sections()}},
        {"time", {"time control (the time section)", time::TimeControl::parameters()}},
        {"output", {"what a run writes (the output section)", algorithm::RunOutput::parameters({})}}};
    if (const auto section = sections.find(args[0]); section != sections.end() && args.size() == 1) {
        out << section->first << ": " << section->second.first << '\n';
        printParams({section->first, section->second.first, &section->second.second, ""}, out);
        return 0;
    }
    const auto alias = keyNames.find(args[0]);
    const std::string family = families.count(args[0]) == 0 && alias != keyNames.end() ? alias->second : args[0];
    const auto it = families.find(family);
    if (it == families.end())
        throw InputError("unknown family \"" + args[0] + "\";" + dictionary::didYouMean(args[0], familyNames) +
                         "\n  families: " + dictionary::joinNames(familyNames) + "\n  sections: case, output, time");
    if (args.size() == 1) {
        for (const auto& [variant, lister] : it->second.variants) {
            if (!variant.empty()) out << variant << ":\n";
            for (const auto& e : lister())
                out << "  " << std::left << std::setw(20) << e.name << e.summary << "   [" << e.library << "]\n";
        }
        return 0;
    }
    bool found = false;
    std::vector<std::string> names;
    for (const auto& [variant, lister] : it->second.variants)
        for (const auto& e : lister()) {
            names.push_back(e.name);
            if (e.name != args[1]) continue;
            found = true;
            out << family << " " << e.name << (variant.empty() ? "" : " (" + variant + ")") << ": " << e.summary
                << "   [" << e.library << "]\n";
            printParams(e, out);
        }
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    if (!found)
        throw InputError("unknown " + args[0] + " \"" + args[1] + "\";" + dictionary::didYouMean(args[1], names) +
                         "\n  valid names: " + dictionary::joinNames(names));
    return 0;
}

}  // namespace numels::cli
