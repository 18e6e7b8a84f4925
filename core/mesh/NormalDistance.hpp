#pragma once
// The normal distance n . d of a face, as the coefficient 1 / (n . d) of a
// normal gradient uses it, floored the way OpenFOAM's nonOrthDeltaCoeffs
// floors it: n . d >= 0.05 |d| (about 87 degrees between d and S_f). Internal
// faces (NonOrthogonalSplit) and boundary faces (PatchField::deltaCoeff, and
// the boundary k_b of the split) use the same rule, so that a skewed or
// inverted wall cell gets a large, finite coefficient instead of 1e300.
// `numels check` reports faces with n . d <= 0 as errors (MeshQuality).
#include "Types.hpp"

#include <algorithm>

namespace numels::mesh {

/// The smallest cos(angle(d, S_f)) the coefficient of a normal gradient admits.
inline constexpr double minDeltaCosine = 0.05;

/// max(S_f . d / |S_f|, 0.05 |d|): the normal distance a normal gradient divides by.
inline double flooredNormalDistance(const Vec3& Sf, double magSf, const Vec3& d) {
    // The 1e-300 only guards a degenerate face (d = 0 or |S_f| = 0: a NaN
    // comes last and loses), which `numels check` rejects.
    return std::max({1e-300, minDeltaCosine * d.norm(), Sf.dot(d) / magSf});
}

}  // namespace numels::mesh
