#pragma once
// Building a function object from its JSON in unit tests, and reading the
// message of one that must not build.
#include "InputError.hpp"
#include "algorithm/FunctionObject.hpp"
#include "registry/Registry.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace numels::test {

inline std::unique_ptr<algorithm::FunctionObject> makeFunction(const mesh::PolyMesh& mesh,
                                                               const fields::FieldStore& store,
                                                               const std::filesystem::path& dir,
                                                               const std::string& json,
                                                               std::optional<double> resumeAfter = {}) {
    return registry::Registry<algorithm::FunctionObject>::instance().create({mesh, store, dir, resumeAfter},
                                                                             Dict::parse(json, "case.json"));
}

/// The InputError `json` gives; empty when it builds.
inline std::string functionError(const mesh::PolyMesh& mesh, const fields::FieldStore& store,
                                 const std::filesystem::path& dir, const std::string& json) {
    try {
        makeFunction(mesh, store, dir, json);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace numels::test
