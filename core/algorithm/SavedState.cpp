#include "algorithm/SavedState.hpp"

#include "InputError.hpp"

#include <algorithm>
#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>

namespace numels::algorithm {

void SavedState::addEntry(Entry entry, Kind kind) {
    for (const auto& e : entries_)
        if (e.name == entry.name) throw std::logic_error("saved state: \"" + entry.name + "\" added twice");
    if (kind == Kind::changesEveryStep) entry.copy.resize(entry.values.size());
    entries_.push_back(std::move(entry));
}

void SavedState::add(std::string name, std::span<double> values, Kind kind) {
    addEntry({std::move(name), values, {}, 1, false}, kind);
}

void SavedState::add(std::string name, std::span<Vec3> values, Kind kind) {
    // Vec3 is three contiguous doubles (Eigen::Vector3d, no padding).
    static_assert(sizeof(Vec3) == 3 * sizeof(double));
    addEntry({std::move(name), std::span<double>(values.data()->data(), 3 * values.size()), {}, 3, false}, kind);
}

void SavedState::addFaceFlux(std::string name, std::span<double> values) {
    addEntry({std::move(name), values, {}, 1, true}, Kind::changesEveryStep);
}

void SavedState::addReplicated(std::string name, std::span<double> values) {
    addEntry({std::move(name), values, {}, 1, false, true}, Kind::changesEveryStep);
}

std::vector<SavedState::Array> SavedState::arrays() const {
    std::vector<Array> out;
    for (const auto& e : entries_) out.push_back({e.name, e.values, e.components, e.faceFlux, e.replicated});
    return out;
}

void SavedState::capture() {
    for (auto& e : entries_)
        if (!e.copy.empty()) std::copy(e.values.begin(), e.values.end(), e.copy.begin());
}

void SavedState::restore() {
    for (auto& e : entries_)
        if (!e.copy.empty()) std::copy(e.copy.begin(), e.copy.end(), e.values.begin());
}

std::vector<std::string> SavedState::names() const {
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.name);
    return out;
}

void SavedState::write(std::ostream& out) const {
    std::vector<std::pair<std::string, std::span<const double>>> named;
    for (const auto& e : entries_) named.emplace_back(e.name, e.values);
    writeArrays(out, named);
}

void SavedState::read(std::istream& in, const std::string& source) {
    std::vector<std::pair<std::string, std::span<double>>> named;
    for (const auto& e : entries_) named.emplace_back(e.name, e.values);
    readArrays(in, named, source);
}

void SavedState::writeArrays(std::ostream& out,
                             const std::vector<std::pair<std::string, std::span<const double>>>& arrays) {
    const std::uint64_t n = arrays.size();
    out.write(reinterpret_cast<const char*>(&n), sizeof(n));
    for (const auto& [name, values] : arrays) {
        const std::uint64_t nameLength = name.size(), size = values.size();
        out.write(reinterpret_cast<const char*>(&nameLength), sizeof(nameLength));
        out.write(name.data(), static_cast<std::streamsize>(nameLength));
        out.write(reinterpret_cast<const char*>(&size), sizeof(size));
        out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(size * sizeof(double)));
    }
}

void SavedState::readArrays(std::istream& in, const std::vector<std::pair<std::string, std::span<double>>>& arrays,
                            const std::string& source) {
    auto fail = [&](const std::string& what) -> void { throw InputError(source + ": " + what); };
    std::uint64_t n = 0;
    if (!in.read(reinterpret_cast<char*>(&n), sizeof(n))) fail("truncated (no array count)");
    if (n != arrays.size())
        fail("holds " + std::to_string(n) + " arrays, this run has " + std::to_string(arrays.size()) +
             " (a checkpoint of another model or version?)");
    for (const auto& [expected, values] : arrays) {
        std::uint64_t nameLength = 0, size = 0;
        if (!in.read(reinterpret_cast<char*>(&nameLength), sizeof(nameLength)) || nameLength > 256)
            fail("truncated or corrupt before array \"" + expected + "\"");
        std::string name(nameLength, '\0');
        if (!in.read(name.data(), static_cast<std::streamsize>(nameLength))) fail("truncated in an array name");
        if (name != expected) fail("array \"" + name + "\" where this run has \"" + expected + "\"");
        if (!in.read(reinterpret_cast<char*>(&size), sizeof(size))) fail("truncated after \"" + name + "\"");
        if (size != values.size())
            fail("array \"" + name + "\" has " + std::to_string(size) + " values, this run's has " +
                 std::to_string(values.size()) + " (another mesh?)");
        if (!in.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(size * sizeof(double))))
            fail("truncated in array \"" + name + "\"");
    }
}

}  // namespace numels::algorithm
