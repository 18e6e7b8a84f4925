#include "HexBlock.hpp"

#include "InputError.hpp"

#include <cmath>
#include <limits>

namespace numels::mesh {

namespace {

// Corners of a block (offsets in i, j, k) in its vertex order.
constexpr int cornerOffset[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                    {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

// blockMesh's simpleGrading: cell sizes in geometric progression, last/first = ratio.
std::vector<double> gradedParameters(Index n, double ratio) {
    std::vector<double> lambda(n + 1);
    const bool uniform = n == 1 || std::abs(ratio - 1.0) < 1e-12;
    const double q = uniform ? 1.0 : std::pow(ratio, 1.0 / static_cast<double>(n - 1));
    for (Index i = 0; i <= n; ++i)
        lambda[i] = uniform ? static_cast<double>(i) / static_cast<double>(n)
                            : (1.0 - std::pow(q, double(i))) / (1.0 - std::pow(q, double(n)));
    lambda[n] = 1.0;
    return lambda;
}

}  // namespace

ParamSpec HexBlock::parameters() {
    ParamSpec spec;
    spec.optional("min", ParamType::vector, "m", "lower corner of a box block (with \"max\")")
        .optional("max", ParamType::vector, "m", "upper corner of a box block (with \"min\")")
        .optional("vertices", ParamType::any, "m",
                  "8 corners [[x,y,z], ...] instead of min/max: 0-3 counter-clockwise seen from above, 4-7 above them")
        .required("cells", ParamType::integerList, "", "number of cells along i, j, k")
        .optional("grading", ParamType::numberList, nlohmann::json::array({1, 1, 1}), "",
                  "last / first cell size along i, j, k (blockMesh's simpleGrading)")
        .optional("patches", ParamType::object, "",
                  "patch of each boundary side: {\"x-\": \"inlet\", ...}; sides shared with another block need none");
    return spec;
}

HexBlock::HexBlock(const Dict& raw, double scale, double refinement) {
    const Dict dict = raw.validated(parameters(), "a block");
    whereBlock_ = dict.where();
    where_ = dict.where("patches");

    const bool box = dict.has("min") || dict.has("max");
    if (box && dict.has("vertices"))
        dict.fail("give either \"min\" and \"max\" (a box) or \"vertices\" (8 corners), not both");
    if (box) {
        if (!dict.has("min") || !dict.has("max")) dict.fail("a box block needs both \"min\" and \"max\"");
        const Vec3 lo = dict.get<Vec3>("min"), hi = dict.get<Vec3>("max");
        for (int d = 0; d < 3; ++d)
            if (!(hi[d] > lo[d]))
                dict.fail("expected max > min in every direction, found min " + Dict::show(dict.json().at("min")) +
                          ", max " + Dict::show(dict.json().at("max")));
        for (int v = 0; v < 8; ++v)
            for (int d = 0; d < 3; ++d) vertices_[v][d] = cornerOffset[v][d] ? hi[d] : lo[d];
    } else if (dict.has("vertices")) {
        const Dict list = dict.sub("vertices");
        if (!list.isArray() || list.size() != 8)
            dict.fail("expected 8 vertices [[x,y,z], ...], found " + Dict::show(list.json()), "vertices");
        for (std::size_t v = 0; v < 8; ++v) vertices_[v] = list.at(v).as<Vec3>();
    } else {
        dict.fail("a block needs \"min\" and \"max\" (a box) or \"vertices\" (8 corners)");
    }
    for (auto& v : vertices_) v *= scale;

    const auto cells = dict.get<std::array<int, 3>>("cells");
    long long total = 1;
    for (int d = 0; d < 3; ++d) {
        if (cells[d] < 1)
            dict.fail("expected at least 1 cell in each direction, found " + Dict::show(dict.json().at("cells")),
                      "cells");
        n_[d] = cells[d] == 1 ? 1 : std::max(1, static_cast<int>(std::lround(cells[d] * refinement)));
        total *= n_[d] + 1;
    }
    if (total > std::numeric_limits<Index>::max() / 4)
        dict.fail("too many cells for the mesh index type (build with NUMELS_INDEX64)", "cells");

    const auto grading = dict.get<std::vector<double>>("grading");
    if (grading.size() != 3)
        dict.fail("expected 3 ratios [gi, gj, gk], found " + Dict::show(dict.json().at("grading")), "grading");
    for (int d = 0; d < 3; ++d) {
        if (!(grading[d] > 0) || !std::isfinite(grading[d]))
            dict.fail("expected positive ratios, found " + Dict::show(dict.json().at("grading")), "grading");
        lambda_[d] = gradedParameters(n_[d], grading[d]);
    }

    if (dict.has("patches")) {
        ParamSpec sides;
        for (const auto& s : sideNames()) sides.optional(s, ParamType::string, "", "patch of side " + s);
        const Dict p = dict.sub("patches").validated(sides, "the sides of a block");
        for (int s = 0; s < nSides; ++s)
            if (p.has(sideNames()[s])) {
                patches_[s] = p.get<std::string>(sideNames()[s]);
                if (patches_[s].empty()) p.fail("expected a patch name, found \"\"", sideNames()[s]);
            }
    }
}

Vec3 HexBlock::point(Index i, Index j, Index k) const {
    const double u = lambda_[0][i], v = lambda_[1][j], w = lambda_[2][k];
    const double weight[8] = {(1 - u) * (1 - v) * (1 - w), u * (1 - v) * (1 - w), u * v * (1 - w),
                              (1 - u) * v * (1 - w),       (1 - u) * (1 - v) * w, u * (1 - v) * w,
                              u * v * w,                   (1 - u) * v * w};
    Vec3 x = Vec3::Zero();
    for (int c = 0; c < 8; ++c) x += weight[c] * vertices_[c];
    return x;
}

}  // namespace numels::mesh
