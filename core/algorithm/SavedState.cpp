#include "algorithm/SavedState.hpp"

#include "InputError.hpp"

#include <algorithm>
#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>

namespace numels::algorithm {

void SavedState::add(std::string name, std::span<double> values, Kind kind) {
    for (const auto& e : entries_)
        if (e.name == name) throw std::logic_error("saved state: \"" + name + "\" added twice");
    entries_.push_back(
        {std::move(name), values, std::vector<double>(kind == Kind::fixed ? 0 : values.size())});
}

void SavedState::add(std::string name, std::span<Vec3> values, Kind kind) {
    // Vec3 is three contiguous doubles (Eigen::Vector3d, no padding).
    static_assert(sizeof(Vec3) == 3 * sizeof(double));
    add(std::move(name), std::span<double>(values.data()->data(), 3 * values.size()), kind);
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
    const std::uint64_t n = entries_.size();
    out.write(reinterpret_cast<const char*>(&n), sizeof(n));
    for (const auto& e : entries_) {
        const std::uint64_t nameLength = e.name.size(), size = e.values.size();
        out.write(reinterpret_cast<const char*>(&nameLength), sizeof(nameLength));
        out.write(e.name.data(), static_cast<std::streamsize>(nameLength));
        out.write(reinterpret_cast<const char*>(&size), sizeof(size));
        out.write(reinterpret_cast<const char*>(e.values.data()), static_cast<std::streamsize>(size * sizeof(double)));
    }
}

void SavedState::read(std::istream& in, const std::string& source) {
    auto fail = [&](const std::string& what) -> void { throw InputError(source + ": " + what); };
    std::uint64_t n = 0;
    if (!in.read(reinterpret_cast<char*>(&n), sizeof(n))) fail("truncated (no array count)");
    if (n != entries_.size())
        fail("holds " + std::to_string(n) + " arrays, this run has " + std::to_string(entries_.size()) +
             " (a checkpoint of another model or version?)");
    for (auto& e : entries_) {
        std::uint64_t nameLength = 0, size = 0;
        if (!in.read(reinterpret_cast<char*>(&nameLength), sizeof(nameLength)) || nameLength > 256)
            fail("truncated or corrupt before array \"" + e.name + "\"");
        std::string name(nameLength, '\0');
        if (!in.read(name.data(), static_cast<std::streamsize>(nameLength))) fail("truncated in an array name");
        if (name != e.name) fail("array \"" + name + "\" where this run has \"" + e.name + "\"");
        if (!in.read(reinterpret_cast<char*>(&size), sizeof(size))) fail("truncated after \"" + name + "\"");
        if (size != e.values.size())
            fail("array \"" + name + "\" has " + std::to_string(size) + " values, this run's has " +
                 std::to_string(e.values.size()) + " (another mesh?)");
        if (!in.read(reinterpret_cast<char*>(e.values.data()), static_cast<std::streamsize>(size * sizeof(double))))
            fail("truncated in array \"" + name + "\"");
    }
}

}  // namespace numels::algorithm
