#pragma once
// Shared by the registry tests: the message of the InputError a call throws.
#include "InputError.hpp"

#include <functional>
#include <string>

namespace numels::test {

/// The InputError's message, or "(no error)".
inline std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace numels::test
