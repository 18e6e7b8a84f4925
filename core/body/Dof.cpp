#include "body/Dof.hpp"

#include "dictionary/Suggest.hpp"

#include <algorithm>

namespace numels::body {

DofMask DofMask::all() {
    DofMask m;
    m.bits_.set();
    return m;
}

DofMask DofMask::parse(const Dict& dict, const std::string& key) {
    const std::vector<std::string> valid(dofNames.begin(), dofNames.end());
    DofMask m;
    const auto names = dict.get<std::vector<std::string>>(key);
    for (std::size_t i = 0; i < names.size(); ++i) {
        const auto it = std::find(valid.begin(), valid.end(), names[i]);
        const Dict where = dict.sub(key).at(i);
        if (it == valid.end())
            where.fail("unknown degree of freedom \"" + names[i] + "\";" + dictionary::didYouMean(names[i], valid) +
                       "\n  degrees of freedom: " + dictionary::joinNames(valid));
        const auto dof = static_cast<Dof>(it - valid.begin());
        if (m.free(dof)) where.fail("\"" + names[i] + "\" is listed twice");
        m.set(dof);
    }
    return m;
}

DofMask& DofMask::set(Dof dof, bool free) {
    bits_[static_cast<std::size_t>(dof)] = free;
    return *this;
}

std::array<bool, 3> DofMask::translations() const { return {bits_[0], bits_[1], bits_[2]}; }

std::array<bool, 3> DofMask::rotations() const { return {bits_[3], bits_[4], bits_[5]}; }

std::vector<std::string> DofMask::names() const {
    std::vector<std::string> out;
    for (std::size_t k = 0; k < 6; ++k)
        if (bits_[k]) out.emplace_back(dofNames[k]);
    return out;
}

}  // namespace numels::body
