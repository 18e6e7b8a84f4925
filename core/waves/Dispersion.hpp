#pragma once
// The linear dispersion relation of gravity waves on water of depth h,
//   omega^2 = g k tanh(k h),
// solved for the wavenumber k given the angular frequency omega (Newton's
// method from Fenton & McKee's explicit estimate, to round-off), or for omega
// given k. It holds to second order too (Stokes), so every wave theory here
// shares it.
//   const double k = waves::wavenumber(2 * pi / T, h, 9.81);
#include "Export.hpp"

namespace numels::waves {

/// k [1/m] of a wave of angular frequency omega [rad/s] on depth h [m] under gravity g [m/s2].
NUMELS_API double wavenumber(double omega, double depth, double g);
/// omega [rad/s] of a wave of wavenumber k [1/m] on depth h [m].
NUMELS_API double angularFrequency(double k, double depth, double g);

}  // namespace numels::waves
