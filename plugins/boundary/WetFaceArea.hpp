#pragma once
// The part of a boundary face below a water surface, for the conditions that
// let water in by the face's wet fraction (stillWaterAlpha, waveAlpha,
// waveVelocity) rather than 0/1 by its centre. The face is the fan of
// triangles about its centre that makes its area vector; on each the depth
// below the surface is taken linear between its corners, which is exact for
// a plane (still water) and second order for a wave.
//   const WetPart wet = wetPart(corners, centre, [&](const Vec3& x) { return eta(x) - z(x); });
#include "Types.hpp"

#include <functional>
#include <span>

namespace numels::boundary {

struct WetPart {
    double fraction = 0;           ///< of the face's area, 0 to 1
    Vec3 centroid = Vec3::Zero();  ///< of the wet part (the face centre if none is wet)
};

/// The wet part of the face with these corners (in order) and centre, given the depth below the surface at a point.
WetPart wetPart(std::span<const Vec3> corners, const Vec3& centre, const std::function<double(const Vec3&)>& depth);

}  // namespace numels::boundary
