#pragma once
// Analysis of wave-gauge records (interfaceHeight histories): a gauge's
// harmonic at the wave's frequency, its mean zero up-crossing period; the
// wavelength from the phases along a gauge array; and the incident and
// reflected waves from two or more gauges, by Goda & Suzuki's two-gauge
// method (1976) or its least-squares extension to more (Mansard & Funke
// 1980). Elevations are taken as eta(t) = mean + A cos(omega t - phi) + ...,
// positions along the direction of travel.
//   const Harmonic h = fitHarmonic(t, eta, omega, 10.0, 20.0);
//   const Reflection r = separateReflection({x1, x2}, {h1, h2}, k);
#include "Export.hpp"

#include <complex>
#include <span>
#include <vector>

namespace numels::waves {

struct Harmonic {
    double mean = 0;       ///< [m]
    double amplitude = 0;  ///< A of the first harmonic [m]
    double phase = 0;      ///< phi [rad]
    double second = 0;     ///< amplitude of the second harmonic [m]
    /// A e^{i phi}: eta = Re(Z e^{-i omega t}).
    std::complex<double> complexAmplitude() const { return std::polar(amplitude, phase); }
};

/// The least-squares fit of mean + two harmonics of omega over t in [from, to].
NUMELS_API Harmonic fitHarmonic(std::span<const double> t, std::span<const double> eta, double omega, double from,
                                double to);

/// The mean time between up-crossings of the record's mean over [from, to];
/// 0 if it crosses fewer than twice.
NUMELS_API double upCrossingPeriod(std::span<const double> t, std::span<const double> eta, double from, double to);

/// The wavenumber of a progressive wave from the phases of gauges at x
/// (phi = k x + phi0): each phase unwrapped to the one nearest kGuess x from
/// the first gauge, then a least-squares line.
NUMELS_API double wavenumberFromPhases(std::span<const double> x, std::span<const double> phase, double kGuess);

struct Reflection {
    double incident = 0;   ///< amplitude [m]
    double reflected = 0;  ///< amplitude [m]
    double coefficient() const { return incident > 0 ? reflected / incident : 0.0; }
};

/// Incident and reflected amplitudes from the gauges' harmonics at x, for
/// wavenumber k: Z_j = I e^{i k x_j} + R e^{-i k x_j}, least squares. Two
/// gauges must be 0.05 to 0.45 wavelengths apart (Goda & Suzuki), else
/// std::invalid_argument.
NUMELS_API Reflection separateReflection(std::span<const double> x, std::span<const Harmonic> gauges, double k);

/// The amplitude loss per wavelength of a wave along the gauges: ln A against x fitted by a line,
/// 1 - e^{slope lambda}.
NUMELS_API double lossPerWavelength(std::span<const double> x, std::span<const double> amplitude, double wavelength);

}  // namespace numels::waves
