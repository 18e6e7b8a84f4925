#pragma once
// A unit-square 2-D block mesh for the field tests, and a field's volume integral.
#include "dictionary/Dict.hpp"
#include "fields/CellField.hpp"
#include "mesh/MeshSource.hpp"

#include <memory>
#include <string>

namespace numels::test {

inline std::unique_ptr<mesh::PolyMesh> unitSquare(int n) {
    const std::string json = R"({"mesh": {"type": "block", "blocks": [{"min": [0, 0, 0], "max": [1, 1, 0.1], "cells": [)" +
                             std::to_string(n) + "," + std::to_string(n) + R"(, 1],
        "patches": {"x-": "left", "x+": "right", "y-": "walls", "y+": "walls", "z-": "frontAndBack", "z+": "frontAndBack"}}],
        "patches": {"left": {"type": "patch"}, "right": {"type": "patch"}, "walls": {"type": "wall"},
                    "frontAndBack": {"type": "empty"}}}})";
    const Dict d = Dict::parse(json, "case.json");
    return registry::Registry<mesh::MeshSource>::instance().create({"."}, d.sub("mesh"))->build();
}

/// The sum of f times the cell volumes.
inline double volumeIntegral(const fields::CellField<double>& f) {
    double s = 0;
    for (Index c = 0; c < f.size(); ++c) s += f[c] * f.mesh().geometry().V[c];
    return s;
}

}  // namespace numels::test
