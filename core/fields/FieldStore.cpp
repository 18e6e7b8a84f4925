#include "fields/FieldStore.hpp"

#include "motion/MeshPlacement.hpp"

#include "InputError.hpp"
#include "dictionary/Suggest.hpp"

#include <algorithm>

namespace numels::fields {

namespace {
template <class Map> [[noreturn]] void missing(const Map& m, const std::string& kind, const std::string& name) {
    std::vector<std::string> names;
    for (const auto& [k, v] : m) names.push_back(k);
    throw InputError("no " + kind + " \"" + name + "\";" + dictionary::didYouMean(name, names) + " known " + kind +
                     "s: " + (names.empty() ? "none" : dictionary::joinNames(names)));
}
}  // namespace

std::vector<std::string> FieldStore::cellFieldNames() const {
    std::vector<std::string> names;
    for (const auto& [k, v] : scalars_) names.push_back(k);
    for (const auto& [k, v] : vectors_) names.push_back(k);
    std::sort(names.begin(), names.end());
    return names;
}

const CellField<double>& FieldStore::scalar(const std::string& name) const {
    const auto it = scalars_.find(name);
    if (it == scalars_.end()) missing(scalars_, "scalar field", name);
    return *it->second;
}

const CellField<Vec3>& FieldStore::vector(const std::string& name) const {
    const auto it = vectors_.find(name);
    if (it == vectors_.end()) missing(vectors_, "vector field", name);
    return *it->second;
}

const std::vector<double>& FieldStore::faceScalar(const std::string& name) const {
    const auto it = faceScalars_.find(name);
    if (it == faceScalars_.end()) missing(faceScalars_, "face field", name);
    return *it->second;
}

const Gravity& FieldStore::gravity(const std::string& who) const {
    if (!hasGravity_)
        throw InputError(who + " needs gravity, which this solver mode does not have (physics.model \"twoPhase\" has it)");
    return gravity_;
}

const waves::Wave& FieldStore::wave(const std::string& who) const {
    if (!wave_) throw InputError(who + " needs a wave: add a \"wave\" section to case.json ({\"type\": \"airy\", ...})");
    return *wave_;
}

const linear::SolveStats& FieldStore::solveStats(const std::string& equation) const {
    const auto it = solves_.find(equation);
    if (it == solves_.end()) missing(solves_, "solved equation", equation);
    return *it->second;
}

std::vector<std::string> FieldStore::equationNames() const {
    std::vector<std::string> names;
    for (const auto& [k, v] : solves_) names.push_back(k);
    return names;
}

const motion::MeshPlacement& FieldStore::placement() const {
    static const motion::MeshPlacement atRest;
    return placement_ ? *placement_ : atRest;
}

}  // namespace numels::fields
