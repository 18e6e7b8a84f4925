#include "dictionary/Dict.hpp"

#include "Types.hpp"
#include "dictionary/Override.hpp"
#include "dictionary/Suggest.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace numels::dictionary {

using Json = nlohmann::json;

namespace {

std::string typeName(const Json& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return "a boolean";
    if (v.is_number_integer() || v.is_number_unsigned()) return "an integer";
    if (v.is_number()) return "a number";
    if (v.is_string()) return "a string";
    if (v.is_array()) return "an array";
    return "an object";
}

bool isIntegral(const Json& v) {
    if (v.is_number_integer() || v.is_number_unsigned()) return true;
    if (!v.is_number_float()) return false;
    const double d = v.get<double>();
    return std::isfinite(d) && d == std::floor(d) && std::abs(d) < 9.0e15;
}

bool matches(const Json& v, ParamType type) {
    auto allOf = [&](auto pred) {
        if (!v.is_array()) return false;
        for (const auto& e : v)
            if (!pred(e)) return false;
        return true;
    };
    switch (type) {
    case ParamType::number: return v.is_number();
    case ParamType::integer: return isIntegral(v);
    case ParamType::boolean: return v.is_boolean();
    case ParamType::string: return v.is_string();
    case ParamType::vector: return v.is_array() && v.size() == 3 && allOf([](const Json& e) { return e.is_number(); });
    case ParamType::numberList: return allOf([](const Json& e) { return e.is_number(); });
    case ParamType::integerList: return allOf([](const Json& e) { return isIntegral(e); });
    case ParamType::stringList: return allOf([](const Json& e) { return e.is_string(); });
    case ParamType::object: return v.is_object();
    case ParamType::objectList: return allOf([](const Json& e) { return e.is_object(); });
    case ParamType::any: return true;
    }
    return true;
}

bool isIndex(const std::string& s) {
    return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// The value of an index; false if it does not fit.
bool toIndex(const std::string& s, std::size_t& value) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    return ec == std::errc() && end == s.data() + s.size();
}

// Whether key path `p` lies in what an override of key path `set` wrote.
bool covers(const std::string& set, const std::string& p) {
    if (set.empty()) return true;
    if (p.compare(0, set.size(), set) != 0) return false;
    return p.size() == set.size() || p[set.size()] == '.' || p[set.size()] == '[';
}

std::string joinPath(const std::string& base, const std::string& key) {
    if (key.empty()) return base;
    if (isIndex(key)) return base + "[" + key + "]";
    return base.empty() ? key : base + "." + key;
}

template <class T> T convert(const Json& v, const Dict& d, const std::string& key);

template <> double convert<double>(const Json& v, const Dict& d, const std::string& key) {
    if (!v.is_number()) d.fail("expected a number, found " + Dict::show(v), key);
    return v.get<double>();
}
// An integer that int holds (a larger one would be cut to garbage).
bool fitsInt(const Json& v) {
    if (!isIntegral(v)) return false;
    const double x = v.get<double>();
    return x >= std::numeric_limits<int>::min() && x <= std::numeric_limits<int>::max();
}

template <> int convert<int>(const Json& v, const Dict& d, const std::string& key) {
    if (!isIntegral(v)) d.fail("expected an integer, found " + Dict::show(v), key);
    if (!fitsInt(v)) d.fail("expected an integer of at most " + std::to_string(std::numeric_limits<int>::max()) +
                                " in size, found " + Dict::show(v), key);
    return static_cast<int>(v.get<double>());
}
template <> long convert<long>(const Json& v, const Dict& d, const std::string& key) {
    if (!isIntegral(v)) d.fail("expected an integer, found " + Dict::show(v), key);
    return static_cast<long>(v.get<double>());
}
template <> bool convert<bool>(const Json& v, const Dict& d, const std::string& key) {
    if (!v.is_boolean()) d.fail("expected true or false, found " + Dict::show(v), key);
    return v.get<bool>();
}
template <> std::string convert<std::string>(const Json& v, const Dict& d, const std::string& key) {
    if (!v.is_string()) d.fail("expected a string, found " + Dict::show(v), key);
    return v.get<std::string>();
}
template <> Vec3 convert<Vec3>(const Json& v, const Dict& d, const std::string& key) {
    if (!matches(v, ParamType::vector)) d.fail("expected a 3-vector [x, y, z], found " + Dict::show(v), key);
    return Vec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
}
template <> std::array<int, 3> convert<std::array<int, 3>>(const Json& v, const Dict& d, const std::string& key) {
    if (!v.is_array() || v.size() != 3 || !matches(v, ParamType::integerList) || !fitsInt(v[0]) || !fitsInt(v[1]) ||
        !fitsInt(v[2]))
        d.fail("expected 3 integers [nx, ny, nz], found " + Dict::show(v), key);
    return {static_cast<int>(v[0].get<double>()), static_cast<int>(v[1].get<double>()),
            static_cast<int>(v[2].get<double>())};
}
template <> std::vector<double> convert<std::vector<double>>(const Json& v, const Dict& d, const std::string& key) {
    if (!matches(v, ParamType::numberList)) d.fail("expected a list of numbers, found " + Dict::show(v), key);
    return v.get<std::vector<double>>();
}
template <> std::vector<int> convert<std::vector<int>>(const Json& v, const Dict& d, const std::string& key) {
    if (!matches(v, ParamType::integerList)) d.fail("expected a list of integers, found " + Dict::show(v), key);
    std::vector<int> out;
    for (const auto& e : v) {
        if (!fitsInt(e)) d.fail("expected a list of integers, found " + Dict::show(e) + " in it", key);
        out.push_back(static_cast<int>(e.get<double>()));
    }
    return out;
}
template <>
std::vector<std::string> convert<std::vector<std::string>>(const Json& v, const Dict& d, const std::string& key) {
    if (!matches(v, ParamType::stringList)) d.fail("expected a list of strings, found " + Dict::show(v), key);
    return v.get<std::vector<std::string>>();
}

// Line and column (1-based) of a byte offset.
std::pair<std::size_t, std::size_t> lineColumn(const std::string& text, std::size_t byte) {
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            col = 1;
        } else {
            ++col;
        }
    }
    return {line, col};
}

}  // namespace

Dict::Dict(std::shared_ptr<Json> root, Json::json_pointer pointer, std::string file, std::string path,
           std::shared_ptr<Notes> notes)
    : root_(std::move(root)), pointer_(std::move(pointer)), file_(std::move(file)), path_(std::move(path)),
      notes_(std::move(notes)) {}

Dict Dict::readFile(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw InputError(file.string() + ": cannot open file (does it exist?)");
    std::stringstream buffer;
    buffer << in.rdbuf();
    return parse(buffer.str(), file.string());
}

Dict Dict::parse(const std::string& text, const std::string& file) {
    try {
        // case.json may carry // and /* */ comments.
        return fromJson(Json::parse(text, nullptr, true, true), file);
    } catch (const Json::parse_error& e) {
        auto [line, col] = lineColumn(text, e.byte == 0 ? 0 : e.byte - 1);
        std::string what = e.what();
        // Keep nlohmann's description, not its "[json.exception...] parse error at line.." prefix.
        const auto colon = what.find(": ", what.find("parse error"));
        if (colon != std::string::npos) what = what.substr(colon + 2);
        throw InputError(file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": JSON syntax error: " + what);
    } catch (const Json::out_of_range& e) {
        // "number overflow parsing '1e999'": no position is given, so the number is looked up.
        const std::string what = e.what();
        const auto open = what.find('\''), close = what.rfind('\'');
        const std::string number = open < close ? what.substr(open + 1, close - open - 1) : "";
        auto [line, col] = lineColumn(text, number.empty() ? 0 : text.find(number));
        throw InputError(file + ":" + std::to_string(line) + ":" + std::to_string(col) +
                         ": JSON number out of range: " + (number.empty() ? what : number) +
                         " (numbers must fit a double)");
    }
}

Dict Dict::fromJson(Json value, std::string file, std::string path) {
    return Dict(std::make_shared<Json>(std::move(value)), Json::json_pointer(), std::move(file), std::move(path),
                std::make_shared<Notes>());
}

Dict Dict::replaced(Json value) const {
    return Dict(std::make_shared<Json>(std::move(value)), Json::json_pointer(), file_, path_, notes_);
}

const Json& Dict::node() const { return (*root_)[pointer_]; }

void Dict::applyOverride(const std::string& assignment) {
    const Override o = parseOverride(assignment);
    const std::string& key = o.assignment;
    Json* n = &(*root_)[pointer_];
    std::string walked;
    for (std::size_t i = 0; i < o.parts.size(); ++i) {
        const std::string& p = o.parts[i].name;
        const bool last = i + 1 == o.parts.size();
        const std::string here = walked.empty() ? "the root of " + where() : walked;
        if (n->is_array()) {
            std::size_t idx = 0;
            if (!isIndex(p) || !toIndex(p, idx))
                throw InputError("--set " + key + ": " + here + " is an array; expected an index, found "" + p + """);
            if (idx > n->size() || (!last && idx == n->size()))
                throw InputError("--set " + key + ": index " + p + " is out of range for " + here + " (size " +
                                 std::to_string(n->size()) + ")");
            if (idx == n->size()) n->push_back(Json());
            n = &(*n)[idx];
        } else if (n->is_object()) {
            if (o.parts[i].bracket)
                throw InputError("--set " + key + ": " + here + " is an object, not an array; [" + p +
                                 "] indexes an array");
            if (!last && !n->contains(p)) {
                std::vector<std::string> names;
                for (const auto& [k, v] : n->items()) names.push_back(k);
                throw InputError("--set " + key + ": no key \"" + p + "\" in " +
                                 (walked.empty() ? std::filesystem::path(file_).filename().string() : walked) + ";" +
                                 didYouMean(p, names));
            }
            n = &(*n)[p];
        } else {
            throw InputError("--set " + key + ": " + here + " is " + typeName(*n) + ", not an object or array");
        }
        walked = joinPath(walked, p);
    }
    *n = o.value;
    notes_->overrides.emplace_back(joinPath(path_, walked), key);
}

bool Dict::has(const std::string& key) const {
    const Json& n = node();
    if (n.is_object()) return n.contains(key);
    std::size_t idx = 0;
    if (n.is_array() && isIndex(key)) return toIndex(key, idx) && idx < n.size();
    return false;
}

const Json& Dict::child(const std::string& key) const {
    const Json& n = node();
    if (!n.is_object()) fail("expected an object with key \"" + key + "\", found " + show(n));
    const auto it = n.find(key);
    if (it == n.end()) fail("missing required key \"" + key + "\"");
    return *it;
}

Dict Dict::childDict(const std::string& key) const {
    child(key);
    return Dict(root_, pointer_ / key, file_, joinPath(path_, key), notes_);
}

template <class T> T Dict::get(const std::string& key) const { return convert<T>(child(key), *this, key); }

template <class T> T Dict::as() const { return convert<T>(node(), *this, ""); }

template <class T> T Dict::getOr(const std::string& key, const T& fallback) const {
    if (node().is_object() && node().contains(key)) return get<T>(key);
    if constexpr (std::is_same_v<T, Vec3>)
        notes_->note(path(key) + " = [" + std::to_string(fallback.x()) + ", " + std::to_string(fallback.y()) +
                                ", " + std::to_string(fallback.z()) + "] (default)");
    else if constexpr (std::is_same_v<T, std::string> || std::is_arithmetic_v<T>)
        notes_->note(path(key) + " = " + show(Json(fallback)) + " (default)");
    return fallback;
}

Dict Dict::sub(const std::string& key) const { return childDict(key); }

std::vector<Dict> Dict::list(const std::string& key) const {
    const Json& v = child(key);
    if (!v.is_array()) fail("expected a list, found " + show(v), key);
    const Dict d = childDict(key);
    std::vector<Dict> out;
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(d.at(i));
    return out;
}

Dict Dict::at(std::size_t i) const {
    const Json& n = node();
    if (!n.is_array()) fail("expected a list, found " + show(n));
    if (i >= n.size()) fail("index " + std::to_string(i) + " is out of range (size " + std::to_string(n.size()) + ")");
    return Dict(root_, pointer_ / i, file_, joinPath(path_, std::to_string(i)), notes_);
}

std::size_t Dict::size() const { return node().is_array() || node().is_object() ? node().size() : 0; }

std::vector<std::string> Dict::keys() const {
    std::vector<std::string> out;
    if (node().is_object())
        for (const auto& [k, v] : node().items()) out.push_back(k);
    return out;
}

Dict Dict::validated(const ParamSpec& spec, const std::string& what) const {
    const Json& n = node();
    if (!n.is_object()) fail("expected an object (the settings of " + what + "), found " + show(n));
    Json filled = n;
    for (const auto& [k, v] : n.items()) {
        const Param* p = spec.find(k);
        if (!p) {
            if (spec.acceptsAnyKey()) continue;
            throw InputError(whereFrom(path_, path(k)) + ": unknown key \"" + k + "\" for " + what + ";" +
                             didYouMean(k, spec.names()) + "\n  valid keys: " + joinNames(spec.names()));
        }
        if (!matches(v, p->type))
            fail("expected " + describe(p->type) + (p->unit.empty() ? "" : " [" + p->unit + "]") + ", found " + show(v),
                 k);
        if (!p->choices.empty()) {
            const std::string s = v.get<std::string>();
            if (std::find(p->choices.begin(), p->choices.end(), s) == p->choices.end())
                fail("unknown choice \"" + s + "\";" + didYouMean(s, p->choices) + "\n  valid choices: " +
                         joinNames(p->choices),
                     k);
        }
    }
    for (const auto& p : spec.params()) {
        if (n.contains(p.name)) continue;
        if (p.required) fail("missing required key \"" + p.name + "\" (" + p.description + ") for " + what);
        if (p.defaultValue) {
            filled[p.name] = *p.defaultValue;
            notes_->note(path(p.name) + " = " + show(*p.defaultValue) + " (default)");
        }
    }
    return Dict(std::make_shared<Json>(std::move(filled)), Json::json_pointer(), file_, path_, notes_);
}

std::string Dict::path(const std::string& key) const { return joinPath(path_, key); }

std::string Dict::where(const std::string& key) const { return whereFrom(path(key), path(key)); }

std::string Dict::whereFrom(const std::string& shown, const std::string& origin) const {
    std::string from = std::filesystem::path(file_).filename().string();
    const auto& set = notes_->overrides;
    const auto it = std::find_if(set.rbegin(), set.rend(), [&](const auto& o) { return covers(o.first, origin); });
    if (it != set.rend()) from = "--set " + it->second;
    return shown.empty() ? from : from + ": " + shown;
}

void Dict::fail(const std::string& message, const std::string& key) const {
    throw InputError(where(key) + ": " + message);
}

std::string Dict::show(const Json& value) {
    std::string s = value.dump();
    if (s.size() > 80) s = s.substr(0, 77) + "...";
    return s;
}

template NUMELS_API double Dict::get<double>(const std::string&) const;
template NUMELS_API int Dict::get<int>(const std::string&) const;
template NUMELS_API long Dict::get<long>(const std::string&) const;
template NUMELS_API bool Dict::get<bool>(const std::string&) const;
template NUMELS_API std::string Dict::get<std::string>(const std::string&) const;
template NUMELS_API Vec3 Dict::get<Vec3>(const std::string&) const;
template NUMELS_API std::array<int, 3> Dict::get<std::array<int, 3>>(const std::string&) const;
template NUMELS_API std::vector<double> Dict::get<std::vector<double>>(const std::string&) const;
template NUMELS_API std::vector<int> Dict::get<std::vector<int>>(const std::string&) const;
template NUMELS_API std::vector<std::string> Dict::get<std::vector<std::string>>(const std::string&) const;
template NUMELS_API double Dict::as<double>() const;
template NUMELS_API std::string Dict::as<std::string>() const;
template NUMELS_API Vec3 Dict::as<Vec3>() const;
template NUMELS_API double Dict::getOr<double>(const std::string&, const double&) const;
template NUMELS_API int Dict::getOr<int>(const std::string&, const int&) const;
template NUMELS_API bool Dict::getOr<bool>(const std::string&, const bool&) const;
template NUMELS_API std::string Dict::getOr<std::string>(const std::string&, const std::string&) const;
template NUMELS_API Vec3 Dict::getOr<Vec3>(const std::string&, const Vec3&) const;

}  // namespace numels::dictionary
