#include "TwoPhasePressure.hpp"

#include "dictionary/Dict.hpp"
#include "mesh/MeshSource.hpp"
#include "registry/Registry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace numels::testing {

std::unique_ptr<mesh::PolyMesh> box(int nx, int ny, int nz, double lx, double ly, double lz) {
    const nlohmann::json sides = {{"x-", "walls"}, {"x+", "walls"}, {"y-", "walls"},
                                  {"y+", "walls"}, {"z-", "walls"}, {"z+", "top"}};
    const nlohmann::json block = {
        {"min", {0, 0, 0}}, {"max", {lx, ly, lz}}, {"cells", {nx, ny, nz}}, {"patches", sides}};
    const nlohmann::json meshDict = {{"type", "block"},
                                     {"blocks", nlohmann::json::array({block})},
                                     {"patches", {{"walls", {{"type", "wall"}}}, {"top", {{"type", "patch"}}}}}};
    const Dict d = Dict::fromJson(meshDict, "case.json", "mesh");
    return registry::Registry<mesh::MeshSource>::instance().create({"."}, d)->build();
}

namespace {

// A divergence-free-looking swirl plus a sink/source pattern: its discrete
// divergence is what a projection sees after a momentum predictor.
Vec3 velocity(const Vec3& x) {
    const double k = 2.0 * std::numbers::pi;
    return {std::sin(k * x.x()) * std::cos(k * x.z()) + 0.3 * x.y(), std::cos(3.0 * x.x() + x.y()),
            -std::cos(k * x.x()) * std::sin(k * x.z()) + 0.2 * std::sin(5.0 * x.y())};
}

}  // namespace

fvm::LduSystem twoPhasePressure(const mesh::PolyMesh& mesh, double cellHeight, const TwoPhaseSettings& s) {
    const auto& g = mesh.geometry();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    std::vector<double> rho(static_cast<std::size_t>(mesh.nCells()));
    for (Index c = 0; c < mesh.nCells(); ++c) {
        const double surface = s.level + s.slope * g.C[c].x();
        const double alpha = std::clamp((surface - (g.C[c].z() - 0.5 * cellHeight)) / cellHeight, 0.0, 1.0);
        rho[c] = alpha * s.rhoWater + (1.0 - alpha) * s.rhoAir;
    }
    fvm::LduSystem eq;
    eq.resize(mesh.nCells(), mesh.nInternalFaces());
    for (Index f = 0; f < mesh.nInternalFaces(); ++f) {
        const double rhoF = g.w[f] * rho[own[f]] + (1.0 - g.w[f]) * rho[nei[f]];
        const double coef = g.magSf[f] / g.d[f].norm() / rhoF;
        eq.diag[own[f]] += coef;
        eq.diag[nei[f]] += coef;
        eq.upper[f] -= coef;
        eq.lower[f] -= coef;
        const double phi = velocity(g.Cf[f]).dot(g.Sf[f]);
        eq.source[own[f]] -= phi;
        eq.source[nei[f]] += phi;
    }
    for (const auto& patch : mesh.patches()) {
        if (!s.openTop || patch.name != "top") continue;
        for (Index f = patch.start; f < patch.start + patch.size; ++f) {
            eq.diag[own[f]] += g.magSf[f] / g.d[f].norm() / rho[own[f]];
            eq.source[own[f]] -= velocity(g.Cf[f]).dot(g.Sf[f]);
        }
    }
    if (!s.openTop) {
        // Consistent to round-off: the sum of b is exactly zero.
        double mean = 0.0;
        for (double b : eq.source) mean += b;
        mean /= static_cast<double>(mesh.nCells());
        for (double& b : eq.source) b -= mean;
    }
    return eq;
}

}  // namespace numels::testing
