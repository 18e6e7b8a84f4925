#pragma once
// Box meshes for the region and clipping tests: a block of hexahedra, and
// copies with their points moved (an affine map, or random interior moves
// that warp the faces).
#include "dictionary/Dict.hpp"
#include "mesh/MeshSource.hpp"
#include "mesh/PolyMesh.hpp"

#include <functional>
#include <memory>
#include <random>
#include <string>

namespace numels::test {

/// [0, size] cut into nx x ny x nz hexahedra, every side one wall patch.
inline std::unique_ptr<mesh::PolyMesh> boxMesh(const Vec3& size, int nx, int ny, int nz) {
    auto number = [](double x) { return std::to_string(x); };
    const std::string json = R"({"type": "block", "blocks": [{"min": [0, 0, 0], "max": [)" + number(size.x()) + "," +
                             number(size.y()) + "," + number(size.z()) + R"(], "cells": [)" + std::to_string(nx) + "," +
                             std::to_string(ny) + "," + std::to_string(nz) + R"(],
        "patches": {"x-": "sides", "x+": "sides", "y-": "sides", "y+": "sides", "z-": "sides", "z+": "sides"}}],
        "patches": {"sides": {"type": "wall"}}})";
    return registry::Registry<mesh::MeshSource>::instance().create({"."}, Dict::parse(json, "case.json"))->build();
}

/// The mesh with every point moved by `move`.
inline std::unique_ptr<mesh::PolyMesh> movedMesh(const mesh::PolyMesh& m, const std::function<Vec3(const Vec3&)>& move) {
    std::vector<Vec3> points;
    for (const Vec3& p : m.points()) points.push_back(move(p));
    return std::make_unique<mesh::PolyMesh>(points, m.faces(), m.owner(), m.neighbour(), m.patches());
}

/// The mesh with each point inside the box [0, size] moved at random by up to
/// `fraction` of the spacing h in each direction; points on the sides stay,
/// so the mesh still fills the box exactly while its faces are warped.
inline std::unique_ptr<mesh::PolyMesh> warpedMesh(const mesh::PolyMesh& m, const Vec3& size, const Vec3& h,
                                                  double fraction, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    return movedMesh(m, [&](const Vec3& p) {
        const Vec3 shift(unit(random) * fraction * h.x(), unit(random) * fraction * h.y(), unit(random) * fraction * h.z());
        for (int k = 0; k < 3; ++k)
            if (std::abs(p[k]) < 1e-12 || std::abs(p[k] - size[k]) < 1e-12) return p;
        return Vec3(p + shift);
    });
}

}  // namespace numels::test
