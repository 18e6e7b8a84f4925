#include "SinusoidalSurface.hpp"

#include "fields/PlaneClipping.hpp"
#include "registry/Registrar.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <numbers>

namespace numels::regions {

SinusoidalSurface::SinusoidalSurface(const fields::RegionContext&, const Dict& dict)
    : direction_(dict.get<Vec3>("direction")), up_(dict.get<Vec3>("up")), level_(dict.get<double>("level")),
      amplitude_(dict.get<double>("amplitude")), phase_(dict.get<double>("phase") * std::numbers::pi / 180) {
    if (direction_.norm() == 0) dict.fail("expected a non-zero direction", "direction");
    if (up_.norm() == 0) dict.fail("expected a non-zero up direction", "up");
    direction_.normalize();
    up_.normalize();
    if (std::abs(direction_.dot(up_)) > 1e-9)
        dict.fail("the direction along the wave must be horizontal, perpendicular to \"up\"", "direction");
    const double wavelength = dict.get<double>("wavelength");
    if (!(wavelength > 0)) dict.fail("expected a positive wavelength", "wavelength");
    const int segments = dict.get<int>("segmentsPerWavelength");
    if (segments < 4) dict.fail("expected at least 4 segments a wavelength", "segmentsPerWavelength");
    k_ = 2 * std::numbers::pi / wavelength;
    segment_ = wavelength / segments;
}

ParamSpec SinusoidalSurface::parameters() {
    ParamSpec s;
    s.required("level", ParamType::number, "m", "mean surface height, up . x")
        .required("amplitude", ParamType::number, "m", "amplitude of the cosine")
        .required("wavelength", ParamType::number, "m", "wavelength along direction")
        .required("up", ParamType::vector, "", "the direction heights are measured along (against gravity)")
        .optional("direction", ParamType::vector, nlohmann::json::array({1, 0, 0}), "",
                  "horizontal direction of the wave, s = direction . x")
        .optional("phase", ParamType::number, 0.0, "deg", "phase of the cosine at s = 0")
        .optional("segmentsPerWavelength", ParamType::integer, 1000, "",
                  "planar segments a wavelength for the cut fraction (height error amplitude (2 pi / N)^2 / 12)");
    return s;
}

double SinusoidalSurface::meanHeight(double s0, double s1) const {
    return level_ + amplitude_ * (std::sin(k_ * s1 + phase_) - std::sin(k_ * s0 + phase_)) / (k_ * (s1 - s0));
}

std::optional<double> SinusoidalSurface::volumeFraction(std::span<const fields::Tetrahedron> cell) const {
    constexpr double inf = std::numeric_limits<double>::infinity();
    double sMin = inf, sMax = -inf, zMin = inf, zMax = -inf, total = 0;
    for (const auto& t : cell) {
        for (const Vec3* p : {&t.a, &t.b, &t.c, &t.d}) {
            const double s = direction_.dot(*p), z = up_.dot(*p);
            sMin = std::min(sMin, s);
            sMax = std::max(sMax, s);
            zMin = std::min(zMin, z);
            zMax = std::max(zMax, z);
        }
        total += t.signedVolume();
    }
    // Wholly below the troughs or above the crests: no clipping.
    if (zMax <= level_ - std::abs(amplitude_)) return 1.0;
    if (zMin >= level_ + std::abs(amplitude_)) return 0.0;
    if (total == 0) return 0.0;

    double inside = 0;
    const auto first = static_cast<long long>(std::floor(sMin / segment_));
    const auto last = static_cast<long long>(std::ceil(sMax / segment_));
    for (long long i = first; i < last; ++i) {
        const double s0 = i * segment_, s1 = (i + 1) * segment_, sMid = 0.5 * (s0 + s1);
        const double slope = (height(s1) - height(s0)) / segment_;
        // z <= mean + slope (s - sMid), and s0 <= s <= s1.
        const std::array<fields::Plane, 3> planes{
            fields::Plane{up_ - slope * direction_, meanHeight(s0, s1) - slope * sMid},
            fields::Plane{-direction_, -s0}, fields::Plane{direction_, s1}};
        for (const auto& t : cell) inside += fields::volumeInside(t, planes);
    }
    return std::clamp(inside / total, 0.0, 1.0);
}

namespace {
const registry::Registrar<fields::Region, SinusoidalSurface> registerSinusoidalSurface{
    "sinusoidalSurface", "the space below a cosine surface (a sloshing tank's or a wave's initial water)",
    SinusoidalSurface::parameters()};
}

}  // namespace numels::regions
