#pragma once
// Plugin family `wave`: a regular wave of the inertial frame (DESIGN.md §2),
// the incoming sea of a wave inlet and the target of a relaxation zone. It
// gives the free-surface elevation, the water's velocity and the dynamic
// pressure at any inertial point and time. The wave runs along a horizontal
// direction e from the inertial origin,
//   theta = k (e . x) - omega t + phase,   z = up . x - h_ref  (still water at z = 0, bottom at -depth),
// with up against gravity and h_ref the still-water level (physics). Every
// theory shares the keys: height H, period T or wavelength (the other from
// the dispersion relation; both only if they agree), depth, direction, phase,
// and a ramp: the wave grows from rest over its first `ramp` seconds, as
// (1 - cos(pi t / ramp)) / 2, so the start does not shock the tank.
//   "wave": {"type": "airy", "height": 0.02, "period": 1.2, "depth": 0.6}
#include "Export.hpp"
#include "Types.hpp"
#include "dictionary/Dict.hpp"
#include "registry/Registry.hpp"

namespace numels::waves {

struct WaveContext {
    Vec3 gravity;           ///< inertial, [m/s2]
    double stillWaterLevel; ///< h_ref: the still water's height along up [m]
};

class NUMELS_API Wave {
public:
    using Context = WaveContext;
    static constexpr std::string_view family = "wave";
    static constexpr std::string_view familyDescription = "the incoming regular wave (case.json \"wave\")";

    Wave(const WaveContext& context, const Dict& dict);
    virtual ~Wave() = default;
    /// The keys every theory reads; a theory adds its own.
    static ParamSpec commonParameters();

    /// Elevation of the surface above still water [m] over the inertial point x (its vertical ignored).
    double elevation(const Vec3& x, double t) const { return ramp(t) * elevationAt(phaseAt(x, t)); }
    /// The water's velocity [m/s] at the inertial point x, inertial axes; above the surface, the surface's.
    Vec3 velocity(const Vec3& x, double t) const;
    /// The pressure above hydrostatic [Pa per kg/m3] at x; above the surface, the surface's.
    double dynamicPressure(const Vec3& x, double t) const;
    /// The slope d(eta)/ds along the direction of travel at x.
    double slope(const Vec3& x, double t) const;

    double height() const { return height_; }
    double period() const { return period_; }
    double wavelength() const { return wavelength_; }
    double wavenumber() const { return k_; }
    double omega() const { return omega_; }
    double depth() const { return depth_; }
    double rampTime() const { return ramp_; }
    const Vec3& direction() const { return direction_; }
    const Vec3& up() const { return up_; }
    /// h_ref: the still-water level along up [m].
    double stillWaterLevel() const { return level_; }
    /// z of the inertial point: its height above still water.
    double heightAboveStillWater(const Vec3& x) const { return up_.dot(x) - level_; }
    /// The growth factor of the ramp at t, 0 to 1.
    double ramp(double t) const;

protected:
    double phaseAt(const Vec3& x, double t) const { return k_ * direction_.dot(x) - omega_ * t + phase_; }
    /// The theory at phase theta: elevation, its derivative d(eta)/d(theta),
    /// velocity along e and up at height z (z <= eta), dynamic pressure.
    virtual double elevationAt(double theta) const = 0;
    virtual double elevationDerivativeAt(double theta) const = 0;
    virtual void velocityAt(double theta, double z, double& alongE, double& alongUp) const = 0;
    virtual double pressureAt(double theta, double z) const = 0;

    double height_, period_, wavelength_, k_, omega_, depth_, g_;

private:
    double phase_, ramp_, level_;
    Vec3 direction_, up_;
};

/// cosh(k(z + h)) / sinh(k h) and sinh(k(z + h)) / sinh(k h) for z <= 0 or
/// a little above, without overflow in deep water.
NUMELS_API double coshRatio(double k, double z, double depth);
NUMELS_API double sinhRatio(double k, double z, double depth);

}  // namespace numels::waves

extern template class numels::registry::Registry<numels::waves::Wave>;
