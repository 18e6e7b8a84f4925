#include "TimeSeriesLoad.hpp"

#include "registry/Registrar.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace numels::body {

namespace {

const std::array<std::string, 7> columns{"t", "Fx", "Fy", "Fz", "Mx", "My", "Mz"};
constexpr const char* columnList = "t, Fx, Fy, Fz, Mx, My, Mz";

std::string trim(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string::npos) return "";
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> splitFields(const std::string& line) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (;;) {
        const auto comma = line.find(',', start);
        fields.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
        if (comma == std::string::npos) return fields;
        start = comma + 1;
    }
}

bool parseNumber(const std::string& field, double& value) {
    const char* end = field.data() + field.size();
    const auto [ptr, ec] = std::from_chars(field.data(), end, value);
    return ec == std::errc() && ptr == end && std::isfinite(value);
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

// A header field names column k when it is the column's name (or "time" for
// t), any case, alone or followed by something that is not a letter or digit
// (a unit: "Fx [N]").
bool namesColumn(const std::string& field, std::size_t k) {
    const std::string f = lower(field);
    for (const std::string& name : {lower(columns[k]), std::string(k == 0 ? "time" : "")}) {
        if (name.empty() || f.compare(0, name.size(), name) != 0) continue;
        if (f.size() == name.size() || !std::isalnum(static_cast<unsigned char>(f[name.size()]))) return true;
    }
    return false;
}

std::string seconds(double t) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.10g", t);
    return text;
}

}  // namespace

TimeSeriesLoad::TimeSeriesLoad(const ForceContext&, const Dict& dict)
    : bodyFrame_(dict.get<std::string>("frame") == "body") {
    read(dict, resolve(dict, dict.get<std::string>("file")));
}

ParamSpec TimeSeriesLoad::parameters() {
    ParamSpec spec;
    spec.required("file", ParamType::string, "",
                  "CSV file of t, Fx, Fy, Fz, Mx, My, Mz [s, N, N m] with a header line; relative to the case folder")
        .choice("frame", {"inertial", "body"}, "inertial",
                "axes of the force and moment: inertial, or body (they turn with the body)");
    return spec;
}

std::filesystem::path TimeSeriesLoad::resolve(const Dict& dict, const std::string& file) {
    const std::filesystem::path path(file);
    if (path.is_absolute()) return path;
    return std::filesystem::path(dict.file()).parent_path() / path;
}

void TimeSeriesLoad::read(const Dict& dict, const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in || std::filesystem::is_directory(path))
        dict.sub("file").fail("cannot open \"" + path.string() + "\"" +
                              (std::filesystem::path(dict.get<std::string>("file")).is_absolute()
                                   ? std::string()
                                   : " (a relative file is taken from the folder of " + dict.file() + ")"));
    const std::string name = path.string();
    std::string line;
    bool header = false;
    int lineNumber = 0, timeLine = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        const std::string text = trim(line);
        if (text.empty() || text[0] == '#') continue;
        const std::string at = name + ":" + std::to_string(lineNumber) + ": ";
        const auto fields = splitFields(text);
        if (fields.size() != columns.size())
            dict.sub("file").fail(at + "expected " + std::to_string(columns.size()) + " columns (" + columnList +
                                  "), found " + std::to_string(fields.size()));
        if (!header) {
            for (std::size_t k = 0; k < fields.size(); ++k)
                if (!namesColumn(fields[k], k))
                    dict.sub("file").fail(at + "expected a header line " + columnList + " (in this order), found \"" +
                                          fields[k] + "\" in column " + std::to_string(k + 1) + " where " + columns[k] +
                                          " belongs");
            header = true;
            continue;
        }
        std::array<double, 7> row{};
        for (std::size_t k = 0; k < fields.size(); ++k)
            if (!parseNumber(fields[k], row[k]))
                dict.sub("file").fail(at + "column " + std::to_string(k + 1) + " (" + columns[k] +
                                      "): expected a finite number, found \"" + fields[k] + "\"");
        if (!times_.empty() && !(row[0] > times_.back()))
            dict.sub("file").fail(at + "time " + seconds(row[0]) + " s is out of time order (after " +
                                  seconds(times_.back()) + " s on line " + std::to_string(timeLine) +
                                  "); the times must increase");
        times_.push_back(row[0]);
        loads_.push_back({row[1], row[2], row[3], row[4], row[5], row[6]});
        timeLine = lineNumber;
    }
    if (times_.empty())
        dict.sub("file").fail(name + ": " + (header ? "no rows after the header" : "no header and no rows") +
                              "; expected a header line " + columnList + " and rows of numbers");
}

Wrench TimeSeriesLoad::compute(const RigidBodyState& state, double time, const FlowView&) const {
    std::array<double, 6> l;
    if (time <= times_.front()) {
        l = loads_.front();
    } else if (time >= times_.back()) {
        l = loads_.back();
    } else {
        // The last row at or before t, and the next.
        const auto next = std::upper_bound(times_.begin(), times_.end(), time);
        const auto i = static_cast<std::size_t>(next - times_.begin()) - 1;
        const double s = (time - times_[i]) / (times_[i + 1] - times_[i]);
        for (std::size_t k = 0; k < 6; ++k) l[k] = loads_[i][k] + s * (loads_[i + 1][k] - loads_[i][k]);
    }
    const Vec3 force(l[0], l[1], l[2]), moment(l[3], l[4], l[5]);
    if (!bodyFrame_) return {force, moment};
    return {state.orientation * force, state.orientation * moment};
}

namespace {
const registry::Registrar<ForceModel, TimeSeriesLoad> registerTimeSeriesLoad{
    "timeSeries", "force and moment from a CSV file of t, Fx, Fy, Fz, Mx, My, Mz, interpolated linearly in time",
    TimeSeriesLoad::parameters()};
}

}  // namespace numels::body
