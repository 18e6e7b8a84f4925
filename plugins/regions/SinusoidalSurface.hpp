#pragma once
// sinusoidalSurface: the space below the surface
//   h(s) = level + amplitude cos(2 pi s / wavelength + phase),
// where s = direction . x runs along a horizontal direction and heights
// z = up . x along "up" (both unit vectors after normalising; they must be
// perpendicular). "up" has no default: 2-D cases here have y up, 3-D ship
// cases z up, and a wrong guess would silently tilt the wave. A sloshing
// tank's first mode in a tank of length L, 0 <= x <= L, y up:
//   {"type": "sinusoidalSurface", "level": 0.5, "amplitude": 0.02, "wavelength": 2, "up": [0, 1, 0], "value": 1}
//
// Cut fraction: s is split into segments of wavelength/segmentsPerWavelength
// (at multiples of that length from s = 0); on each the surface is replaced
// by the plane with the chord's slope and the segment's exact mean height,
// and the cell's tetrahedra are clipped exactly by that plane and the
// segment's two ends (PlaneClipping.hpp). The plane lies within
// amplitude (2 pi / N)^2 / 12 of h (N segments a wavelength: 3.3e-6
// amplitude at the default 1000), and the water over each whole segment is
// exact, so a column's volume errs only in its end segments.
#include "fields/Region.hpp"

#include <cmath>

namespace numels::regions {

class SinusoidalSurface : public fields::Region {
public:
    SinusoidalSurface(const fields::RegionContext&, const Dict& dict);
    static ParamSpec parameters();
    bool contains(const Vec3& x) const override { return up_.dot(x) <= height(direction_.dot(x)); }
    std::optional<double> volumeFraction(std::span<const fields::Tetrahedron> cell) const override;
    /// The surface height h(s) [m].
    double height(double s) const { return level_ + amplitude_ * std::cos(k_ * s + phase_); }

private:
    /// The mean of h over [s0, s1].
    double meanHeight(double s0, double s1) const;

    Vec3 direction_, up_;
    double level_, amplitude_, k_, phase_;
    double segment_;  ///< segment length along s [m]
};

}  // namespace numels::regions
