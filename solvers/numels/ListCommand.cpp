#include "ListCommand.hpp"

#include "InputError.hpp"
#include "dictionary/Suggest.hpp"
#include "ModeSections.hpp"
#include "algorithm/Case.hpp"
#include "algorithm/RunOutput.hpp"
#include "registry/Catalogue.hpp"
#include "time/TimeControl.hpp"

#include <algorithm>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>

namespace numels::cli {

namespace {

using registry::Catalogue;

void printParams(const registry::EntryInfo& e, std::ostream& out) {
    if (!e.params || e.params->params().empty()) {
        out << "  (no parameters)\n";
        return;
    }
    // Columns as wide as their longest entry (a key of 22 letters ran into its type).
    std::size_t keyWidth = 3, typeWidth = 4, defaultWidth = 7, unitWidth = 6;
    const auto typeOf = [](const dictionary::Param& p) {
        return p.choices.empty() ? dictionary::describe(p.type) : std::string("one of");
    };
    const auto defaultOf = [](const dictionary::Param& p) {
        return p.required ? std::string("(required)") : p.defaultValue ? p.defaultValue->dump() : "(optional)";
    };
    for (const auto& p : e.params->params()) {
        keyWidth = std::max(keyWidth, p.name.size());
        typeWidth = std::max(typeWidth, typeOf(p).size());
        defaultWidth = std::min<std::size_t>(std::max(defaultWidth, defaultOf(p).size()), 30);
        unitWidth = std::max(unitWidth, p.unit.size());  // "N m s/rad" ran into its description
    }
    const auto column = [](std::size_t w) { return std::setw(static_cast<int>(w + 2)); };
    out << "  " << std::left << column(keyWidth) << "key" << column(typeWidth) << "type" << column(defaultWidth)
        << "default" << column(unitWidth) << "unit" << "description\n";
    for (const auto& p : e.params->params()) {
        out << "  " << column(keyWidth) << p.name << column(typeWidth) << typeOf(p) << column(defaultWidth)
            << defaultOf(p) << column(unitWidth) << (p.unit.empty() ? "-" : p.unit) << p.description;
        if (!p.choices.empty()) out << " [" << dictionary::joinNames(p.choices) << "]";
        out << '\n';
    }
}

// Where case.json names a plugin of each family.
const std::map<std::string, std::string>& familyKeys() {
    static const std::map<std::string, std::string> keys{
        {"vof", "schemes.convection.alpha"},   {"convection", "schemes.convection.U"},
        {"gradient", "schemes.gradient"},       {"linearSolver", "solvers.p"},
        {"function", "output.functions[0]"},    {"meshSource", "mesh"},
        {"region", "initial.alpha.regions[0]"}, {"velocityField", "physics.velocity"},
        {"boundary", "boundary.PATCH.FIELD"},   {"decomposition", "decomposition"},
        {"pointDisplacement", "mesh.displacement"}, {"force", "bodies[0].forces[0]"},
        {"model", "physics"}};
    return keys;
}

// How case.json writes a plugin with its parameters: the name under "type"
// ("model" for a solver mode) and every parameter that has a default, e.g.
//   schemes.convection.alpha: {"type": "CICSAM", "kGamma": 1.0}
void printExample(const std::string& family, const registry::EntryInfo& e, std::ostream& out) {
    if (!e.params || e.params->params().empty()) return;
    nlohmann::ordered_json example;
    example[family == "model" ? "model" : "type"] = e.name;
    bool required = false;
    for (const auto& p : e.params->params()) {
        if (p.name == "type" || p.name == "model") continue;
        if (p.defaultValue && !p.required) example[p.name] = *p.defaultValue;
        required = required || p.required;
    }
    const auto key = familyKeys().find(family);
    out << "example" << (required ? " (with the required keys added)" : "") << ":\n  "
        << (key == familyKeys().end() ? "" : key->second + ": ") << example.dump() << '\n';
}

// The sections whose keys depend on the model, one table per built-in mode.
void printModeSection(const std::string& section, std::ostream& out) {
    out << section << ": the " << section << " section; its keys depend on physics.model\n";
    for (const auto& m : modeSections()) {
        const dictionary::ParamSpec& spec =
            section == "physics" ? m.physics : section == "schemes" ? m.schemes : m.solvers;
        out << "model " << m.model << ":\n";
        printParams({section, "", &spec, ""}, out);
        if (section == "solvers" && m.alphaSolver) {
            out << "model " << m.model << ", solvers.alpha:\n";
            printParams({"alpha", "", &*m.alphaSolver, ""}, out);
        }
    }
    if (section == "solvers")
        out << "A linear solver is {\"type\": NAME, ...} with NAME from numels list linearSolver; "
               "numels list linearSolver NAME shows its keys.\n";
    if (section == "schemes")
        out << "A scheme with parameters is an object: \"alpha\": {\"type\": \"CICSAM\", \"kGamma\": 0.5}; "
               "numels list vof CICSAM shows them.\n";
    if (section == "physics") out << "numels list model NAME shows a mode's physics keys alone.\n";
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
        out << "sections (numels list SECTION): case, output, physics, schemes, solvers, time\n";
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
    if (args.size() == 1 && (args[0] == "physics" || args[0] == "schemes" || args[0] == "solvers")) {
        printModeSection(args[0], out);
        return 0;
    }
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
                         "\n  families: " + dictionary::joinNames(familyNames) + "\n  sections: case, output, physics, schemes, solvers, time");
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
            printExample(family, e, out);
        }
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    if (!found)
        throw InputError("unknown " + args[0] + " \"" + args[1] + "\";" + dictionary::didYouMean(args[1], names) +
                         "\n  valid names: " + dictionary::joinNames(names));
    return 0;
}

}  // namespace numels::cli
