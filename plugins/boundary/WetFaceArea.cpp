#include "WetFaceArea.hpp"

#include <algorithm>
#include <array>
#include <vector>

namespace numels::boundary {

namespace {

struct Moments {
    double area = 0;
    Vec3 first = Vec3::Zero();  ///< area times centroid
    void add(double a, const Vec3& centroid) {
        area += a;
        first += a * centroid;
    }
};

// The wet part (depth d > 0) of triangle p[0..2] with depths d[0..2].
void addWetTriangle(std::array<Vec3, 3> p, std::array<double, 3> d, Moments& wet) {
    const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    const int nWet = (d[0] > 0) + (d[1] > 0) + (d[2] > 0);
    if (nWet == 0 || area == 0) return;
    const Vec3 centroid = (p[0] + p[1] + p[2]) / 3.0;
    if (nWet == 3) return wet.add(area, centroid);
    // The odd corner (alone on its side of the surface) first.
    for (int i : {1, 2})
        if ((d[i] > 0) != (d[(i + 1) % 3] > 0) && (d[i] > 0) != (d[(i + 2) % 3] > 0)) {
            std::swap(p[0], p[i]);
            std::swap(d[0], d[i]);
        }
    const double t1 = d[0] / (d[0] - d[1]), t2 = d[0] / (d[0] - d[2]);
    const Vec3 q1 = p[0] + t1 * (p[1] - p[0]), q2 = p[0] + t2 * (p[2] - p[0]);
    const double cornerArea = area * t1 * t2;
    const Vec3 cornerCentroid = (p[0] + q1 + q2) / 3.0;
    if (d[0] > 0) return wet.add(cornerArea, cornerCentroid);
    const double rest = area - cornerArea;
    if (rest > 0) wet.add(rest, (area * centroid - cornerArea * cornerCentroid) / rest);
}

}  // namespace

WetPart wetPart(std::span<const Vec3> corners, const Vec3& centre, const std::function<double(const Vec3&)>& depth) {
    Moments wet;
    double total = 0;
    const double dc = depth(centre);
    const std::size_t n = corners.size();
    std::vector<double> d(n);
    for (std::size_t k = 0; k < n; ++k) d[k] = depth(corners[k]);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t next = (k + 1) % n;
        total += 0.5 * (corners[k] - centre).cross(corners[next] - centre).norm();
        addWetTriangle({corners[k], corners[next], centre}, {d[k], d[next], dc}, wet);
    }
    WetPart part;
    part.fraction = total > 0 ? std::clamp(wet.area / total, 0.0, 1.0) : (dc > 0 ? 1.0 : 0.0);
    part.centroid = wet.area > 0 ? Vec3(wet.first / wet.area) : centre;
    return part;
}

}  // namespace numels::boundary
