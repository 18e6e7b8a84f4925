#include "fields/PlaneClipping.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace numels::fields {

namespace {

// Where the edge from p (inside, dp <= 0) to q (outside, dq > 0) meets the plane.
Vec3 crossing(const Vec3& p, double dp, const Vec3& q, double dq) { return p + (dp / (dp - dq)) * (q - p); }

// A prism with ends (a, b, c) and (d, e, f), lateral edges a-d, b-e, c-f, in three tetrahedra.
template <class Next> double prismVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e,
                                         const Vec3& f, Next&& next) {
    return next(Tetrahedron{a, b, c, d}) + next(Tetrahedron{b, c, d, e}) + next(Tetrahedron{c, d, e, f});
}

// Absolute volume inside planes[0..]: pieces are cut without regard to their
// orientation, so only magnitudes are summed.
double magnitudeInside(const Tetrahedron& t, std::span<const Plane> planes) {
    if (planes.empty()) return std::abs(t.signedVolume());
    const Plane& plane = planes.front();
    const std::array<Vec3, 4> v{t.a, t.b, t.c, t.d};
    std::array<double, 4> dist;
    std::array<int, 4> in, out;
    int nIn = 0, nOut = 0;
    for (int k = 0; k < 4; ++k) {
        dist[k] = plane.normal.dot(v[k]) - plane.offset;
        // A vertex on the plane counts as inside: the piece beyond it has no volume.
        if (dist[k] <= 0)
            in[nIn++] = k;
        else
            out[nOut++] = k;
    }
    const auto rest = planes.subspan(1);
    auto next = [&](const Tetrahedron& piece) { return magnitudeInside(piece, rest); };
    auto cut = [&](int i, int o) { return crossing(v[i], dist[i], v[o], dist[o]); };
    switch (nIn) {
    case 0:
        return 0.0;
    case 1: {  // the corner at the inside vertex
        const int i = in[0];
        return next(Tetrahedron{v[i], cut(i, out[0]), cut(i, out[1]), cut(i, out[2])});
    }
    case 2: {  // a prism between the inside edge and the cut quadrilateral
        const int i = in[0], j = in[1];
        return prismVolume(v[i], cut(i, out[0]), cut(i, out[1]), v[j], cut(j, out[0]), cut(j, out[1]), next);
    }
    case 3: {  // the tetrahedron less its outside corner: a prism
        const int o = out[0];
        return prismVolume(v[in[0]], v[in[1]], v[in[2]], cut(in[0], o), cut(in[1], o), cut(in[2], o), next);
    }
    default:
        return next(t);
    }
}

}  // namespace

double volumeInside(const Tetrahedron& t, std::span<const Plane> planes) {
    const double v = t.signedVolume();
    return v < 0 ? -magnitudeInside(t, planes) : magnitudeInside(t, planes);
}

double fractionInside(std::span<const Tetrahedron> cell, std::span<const Plane> planes) {
    double inside = 0, total = 0;
    for (const Tetrahedron& t : cell) {
        inside += volumeInside(t, planes);
        total += t.signedVolume();
    }
    return total != 0 ? std::clamp(inside / total, 0.0, 1.0) : 0.0;
}

}  // namespace numels::fields
