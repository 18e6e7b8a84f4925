#pragma once
// The six degrees of freedom of a rigid body and a set of them, as case.json
// names them ("dof": ["heave", "pitch"]): surge, sway, heave along x, y, z;
// roll, pitch, yaw about x, y, z. Which frame the axes are taken in (inertial
// or the body's own) is the body's `dofFrame` key, not part of the set.
#include "Export.hpp"
#include "dictionary/Dict.hpp"

#include <array>
#include <bitset>
#include <string>
#include <vector>

namespace numels::body {

enum class Dof { surge, sway, heave, roll, pitch, yaw };

/// The case.json names, in Dof order.
inline constexpr std::array<const char*, 6> dofNames{"surge", "sway", "heave", "roll", "pitch", "yaw"};

class NUMELS_API DofMask {
public:
    DofMask() = default;
    /// All six free.
    static DofMask all();
    /// The names in the string list `key` of `dict`; a misspelt name fails
    /// with "did you mean", a repeated one too.
    static DofMask parse(const Dict& dict, const std::string& key);

    DofMask& set(Dof dof, bool free = true);
    bool free(Dof dof) const { return bits_[static_cast<std::size_t>(dof)]; }
    /// Free translations (x, y, z) and rotations (x, y, z) as 0/1 flags.
    std::array<bool, 3> translations() const;
    std::array<bool, 3> rotations() const;
    int count() const { return static_cast<int>(bits_.count()); }
    std::vector<std::string> names() const;

private:
    std::bitset<6> bits_;
};

}  // namespace numels::body
