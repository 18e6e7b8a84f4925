#include "waves/WaveAnalysis.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace numels::waves {

namespace {
constexpr double twoPi = 2 * std::numbers::pi;

/// Slope of the least-squares line through (x, y).
double lineSlope(std::span<const double> x, std::span<const double> y) {
    const double n = static_cast<double>(x.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sx += x[i];
        sy += y[i];
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
    }
    const double d = n * sxx - sx * sx;
    if (x.size() < 2 || d == 0) throw std::invalid_argument("a line needs two distinct positions");
    return (n * sxy - sx * sy) / d;
}
}  // namespace

Harmonic fitHarmonic(std::span<const double> t, std::span<const double> eta, double omega, double from, double to) {
    Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> b = Eigen::Matrix<double, 5, 1>::Zero();
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] < from || t[i] > to || !std::isfinite(eta[i])) continue;
        const double w = omega * t[i];
        Eigen::Matrix<double, 5, 1> row;
        row << 1.0, std::cos(w), std::sin(w), std::cos(2 * w), std::sin(2 * w);
        A += row * row.transpose();
        b += row * eta[i];
        ++n;
    }
    if (n < 5) throw std::invalid_argument("fitHarmonic: fewer than 5 samples in the window");
    const Eigen::Matrix<double, 5, 1> c = A.ldlt().solve(b);
    // A cos(w t - phi) = A cos(phi) cos(w t) + A sin(phi) sin(w t).
    Harmonic h;
    h.mean = c[0];
    h.amplitude = std::hypot(c[1], c[2]);
    h.phase = std::atan2(c[2], c[1]);
    h.second = std::hypot(c[3], c[4]);
    return h;
}

double upCrossingPeriod(std::span<const double> t, std::span<const double> eta, double from, double to) {
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] >= from && t[i] <= to) {
            sum += eta[i];
            ++n;
        }
    if (n < 2) return 0.0;
    const double mean = sum / n;
    double first = -1, last = -1;
    int crossings = 0;
    for (std::size_t i = 1; i < t.size(); ++i) {
        if (t[i - 1] < from || t[i] > to) continue;
        const double a = eta[i - 1] - mean, b = eta[i] - mean;
        if (a < 0 && b >= 0) {
            const double tc = t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a);
            if (crossings == 0) first = tc;
            last = tc;
            ++crossings;
        }
    }
    return crossings >= 2 ? (last - first) / (crossings - 1) : 0.0;
}

double wavenumberFromPhases(std::span<const double> x, std::span<const double> phase, double kGuess) {
    std::vector<double> unwrapped(phase.size());
    for (std::size_t i = 0; i < phase.size(); ++i) {
        const double expected = phase[0] + kGuess * (x[i] - x[0]);
        unwrapped[i] = phase[i] + twoPi * std::round((expected - phase[i]) / twoPi);
    }
    return lineSlope(x, unwrapped);
}

Reflection separateReflection(std::span<const double> x, std::span<const Harmonic> gauges, double k) {
    using C = std::complex<double>;
    if (x.size() < 2 || x.size() != gauges.size()) throw std::invalid_argument("separateReflection: two gauges or more");
    if (x.size() == 2) {
        const double spacing = std::abs(x[1] - x[0]) * k / twoPi;
        if (spacing < 0.05 || spacing > 0.45)
            throw std::invalid_argument("two gauges must be 0.05 to 0.45 wavelengths apart (Goda & Suzuki); these are " +
                                        std::to_string(spacing));
    }
    Eigen::MatrixXcd M(static_cast<Eigen::Index>(x.size()), 2);
    Eigen::VectorXcd z(static_cast<Eigen::Index>(x.size()));
    for (std::size_t j = 0; j < x.size(); ++j) {
        const auto r = static_cast<Eigen::Index>(j);
        M(r, 0) = std::exp(C(0, k * x[j]));
        M(r, 1) = std::exp(C(0, -k * x[j]));
        z(r) = gauges[j].complexAmplitude();
    }
    const Eigen::Vector2cd ir = (M.adjoint() * M).ldlt().solve(M.adjoint() * z);
    return {std::abs(ir(0)), std::abs(ir(1))};
}

double lossPerWavelength(std::span<const double> x, std::span<const double> amplitude, double wavelength) {
    std::vector<double> logA(amplitude.size());
    for (std::size_t i = 0; i < amplitude.size(); ++i) logA[i] = std::log(amplitude[i]);
    return 1.0 - std::exp(lineSlope(x, logA) * wavelength);
}

}  // namespace numels::waves
