#pragma once
// Shared by the dictionary tests: a small case dictionary, and the message of
// the InputError a call throws.
#include "InputError.hpp"
#include "dictionary/Dict.hpp"

#include <functional>
#include <string>

namespace numels::test {

inline Dict sampleCase() {
    return Dict::parse(R"({
  "mesh": {"type": "block", "blocks": [{"min": [0, 0, 0], "max": [1, 1, 0.1], "cells": [4, 4, 1]}]},
  "time": {"endTime": 2.0, "deltaT": 0.01},
  "schemes": {"convection": {"alpha": "CICSAM"}}
})",
                       "case.json");
}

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
