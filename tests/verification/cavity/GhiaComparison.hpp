#pragma once
// A steady cavity run against Ghia, Ghia & Shin (1982): the RMS differences
// of u along x = 0.5 and v along y = 0.5 at their 17 points, in lid-speed
// units, and their primary vortex, at Re = 100 or 1000.
#include "CaseRunner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace numels::verification {

inline double rms(const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(s / static_cast<double>(a.size()));
}

struct GhiaErrors {
    double u, v;
};

inline GhiaErrors ghiaErrors(const FlowRun& r, int Re) {
    const auto u = ReferenceTable::read(referenceDataDir() / "ghia1982_table1_u_vertical_centreline.csv");
    const auto v = ReferenceTable::read(referenceDataDir() / "ghia1982_table2_v_horizontal_centreline.csv");
    std::vector<Vec3> onVertical, onHorizontal;
    for (double y : u.column("y")) onVertical.emplace_back(0.5, std::clamp(y, 1e-9, 1 - 1e-9), 0.05);
    for (double x : v.column("x")) onHorizontal.emplace_back(std::clamp(x, 1e-9, 1 - 1e-9), 0.5, 0.05);
    const std::string re = std::to_string(Re);
    return {rms(sampleComponent(r.solver->U(), 0, onVertical), u.column("u_Re" + re)),
            rms(sampleComponent(r.solver->U(), 1, onHorizontal), v.column("v_Re" + re))};
}

/// Ghia's primary vortex (psi_min and its centre) at Re.
inline Vortex ghiaVortex(int Re) {
    const auto table = ReferenceTable::read(referenceDataDir() / "ghia1982_primary_vortex.csv");
    const auto res = table.column("Re");
    for (std::size_t i = 0; i < res.size(); ++i)
        if (res[i] == Re) return {table.column("psi_min")[i], table.column("x_c")[i], table.column("y_c")[i]};
    throw std::runtime_error("no Ghia vortex at Re = " + std::to_string(Re));
}

}  // namespace numels::verification
