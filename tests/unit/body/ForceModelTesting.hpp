#pragma once
// What the force-model tests share: still water to read, a model from its
// case.json text, and the message of the input error a text gives.
#include "InputError.hpp"
#include "body/ForceModel.hpp"

#include <memory>
#include <numbers>
#include <string>

namespace numels::body::forceTesting {

class StillWater : public FlowView {
public:
    Vec3 velocity(const Vec3&) const override { return Vec3::Zero(); }
    double density(const Vec3&) const override { return 998.2; }
};

inline std::unique_ptr<ForceModel> make(const std::string& json, const std::string& body = "hull") {
    return registry::Registry<ForceModel>::instance().create({body}, Dict::parse(json, "case.json"));
}

/// The InputError's message, or "" if the text makes a model.
inline std::string errorOf(const std::string& json) {
    try {
        make(json);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

inline constexpr double degree = std::numbers::pi / 180.0;

}  // namespace numels::body::forceTesting
