#pragma once
// Meshes and decompositions for the parallel tests: a block mesh from JSON and
// the cell ranks of a named decomposition.
#include "dictionary/Dict.hpp"
#include "mesh/CyclicJoin.hpp"
#include "mesh/MeshSource.hpp"
#include "parallel/Decomposition.hpp"

#include <memory>
#include <string>
#include <vector>

namespace numels::parallel::test {

inline std::unique_ptr<mesh::PolyMesh> meshFromJson(const std::string& meshJson) {
    const Dict root = Dict::parse("{\"mesh\": " + meshJson + "}", "case.json");
    return registry::Registry<mesh::MeshSource>::instance().create({"."}, root.sub("mesh"))->build();
}

inline std::vector<int> decompose(const mesh::PolyMesh& mesh, const std::string& json, int nParts) {
    const Dict root = Dict::parse("{\"decomposition\": " + json + "}", "case.json");
    return registry::Registry<Decomposition>::instance().create({}, root.sub("decomposition"))->partition(mesh, nParts);
}

/// A graded 3-D box of 10 x 6 x 4 cells, inlet, outlet and walls, periodic in z.
inline std::unique_ptr<mesh::PolyMesh> periodicBox() {
    const auto box = meshFromJson(R"({"type": "block", "blocks": [{"min": [0, 0, 0], "max": [1, 0.6, 0.4],
        "cells": [10, 6, 4], "grading": [2, 0.5, 1], "patches": {"x-": "inlet", "x+": "outlet", "y-": "walls",
        "y+": "walls", "z-": "back", "z+": "front"}}], "patches": {"inlet": {"type": "patch"},
        "outlet": {"type": "patch"}, "walls": {"type": "wall"}, "back": {"type": "patch"},
        "front": {"type": "patch"}}})");
    return mesh::joinCyclicPatches(
        *box, Dict::parse(R"({"cyclic": [{"patches": ["back", "front"]}]})", "case.json").sub("cyclic"));
}

}  // namespace numels::parallel::test
