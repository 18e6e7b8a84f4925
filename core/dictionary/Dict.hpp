#pragma once
// A view of one node of a case dictionary (case.json) that knows where it is:
// the file and the key path (bodies[0].forces[1].angle). Reads are typed; a
// wrong type, a missing key or an unknown key is an InputError that says the
// file, the full key path, what was expected and what was found.
//
//   const Dict caseDict = Dict::readFile("cases/cavity/case.json");
//   const Dict time = caseDict.sub("time").validated(Time::parameters(), "time");
//   const double endTime = time.get<double>("endTime");
#include "Export.hpp"
#include "InputError.hpp"
#include "dictionary/ParamSpec.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <algorithm>
#include <vector>

namespace numels::dictionary {

/// What is worth keeping in the log: the defaults that were filled in, and
/// the --set overrides applied (errors in their values name them).
struct Notes {
    std::vector<std::string> lines;
    /// Keeps `line` once: a section read twice notes its defaults once.
    void note(std::string line) {
        if (std::find(lines.begin(), lines.end(), line) == lines.end()) lines.push_back(std::move(line));
    }
    /// Key path (as path() spells it, e.g. mesh.blocks[0].cells) and the KEY=VALUE given.
    std::vector<std::pair<std::string, std::string>> overrides;
};

class NUMELS_API Dict {
public:
    /// Parse a JSON file (// and /* */ comments allowed); a syntax error names file:line:column.
    static Dict readFile(const std::filesystem::path& file);
    /// Parse JSON text (`file` is only used in messages).
    static Dict parse(const std::string& text, const std::string& file);
    /// Wrap a JSON value.
    static Dict fromJson(nlohmann::json value, std::string file, std::string path = "");

    /// Another value at this node's place (same file, path and notes), e.g. a
    /// section with a key taken out.
    Dict replaced(nlohmann::json value) const;

    /// Apply `--set key.path=VALUE` to the whole dictionary (VALUE is JSON;
    /// a bare word is taken as a string). Array indices as `a.0.b` or `a[0].b`.
    /// A malformed KEY or VALUE is an error (dictionary/Override.hpp); errors
    /// later found in the value say "--set KEY=VALUE" instead of the file.
    void applyOverride(const std::string& assignment);

    bool has(const std::string& key) const;
    bool isObject() const { return node().is_object(); }
    bool isString() const { return node().is_string(); }
    bool isArray() const { return node().is_array(); }

    /// A required value of type T (double, int, long, bool, std::string, Vec3,
    /// std::vector<double|int|std::string>, std::array<int, 3>).
    template <class T> T get(const std::string& key) const;
    /// This node itself as T.
    template <class T> T as() const;
    /// An optional value; the default used is noted for the log.
    template <class T> T getOr(const std::string& key, const T& fallback) const;

    /// A required sub-object (or any node: a string naming a plugin is fine).
    Dict sub(const std::string& key) const;
    /// The elements of a required array.
    std::vector<Dict> list(const std::string& key) const;
    /// Element i of this array.
    Dict at(std::size_t i) const;
    std::size_t size() const;
    /// Keys of this object, in file order as nlohmann keeps them (sorted).
    std::vector<std::string> keys() const;

    /// Check keys against a spec: unknown keys ("did you mean"), required
    /// keys, types and choices; returns a copy with the defaults filled in.
    /// `what` names the thing in messages (e.g. "block mesh").
    Dict validated(const ParamSpec& spec, const std::string& what) const;

    /// "case.json: mesh.blocks[0].cells" (this node, or a key below it);
    /// "--set KEY=VALUE: mesh.blocks[0].cells" where that override set it.
    std::string where(const std::string& key = "") const;
    std::string path(const std::string& key = "") const;
    const std::string& file() const { return file_; }
    /// Throw an InputError located at this node (or key).
    [[noreturn]] void fail(const std::string& message, const std::string& key = "") const;

    const nlohmann::json& json() const { return node(); }
    /// Short printable form of a value for messages (long values are cut).
    static std::string show(const nlohmann::json& value);
    Notes& notes() const { return *notes_; }

private:
    Dict(std::shared_ptr<nlohmann::json> root, nlohmann::json::json_pointer pointer, std::string file,
         std::string path, std::shared_ptr<Notes> notes);
    const nlohmann::json& node() const;
    const nlohmann::json& child(const std::string& key) const;
    Dict childDict(const std::string& key) const;
    /// Where `shown` is, said from the origin of `origin` (the file, or the --set that wrote it).
    std::string whereFrom(const std::string& shown, const std::string& origin) const;

    std::shared_ptr<nlohmann::json> root_;
    nlohmann::json::json_pointer pointer_;
    std::string file_;
    std::string path_;
    std::shared_ptr<Notes> notes_;
};

}  // namespace numels::dictionary

namespace numels {
using dictionary::Dict;
using dictionary::ParamSpec;
using dictionary::ParamType;
}  // namespace numels
