#include "mesh/Hydrostatics.hpp"

#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace numels::mesh {

namespace {

// The sums every figure is made of, in plane coordinates (xi along the
// hull, eta across, zeta up from the plane); n is out of the hull.
struct Sums {
    enum : int { volume, xiMoment, etaMoment, zetaMoment, waterplane, xiFirst, etaFirst, xiSecond, etaSecond, wetted, count };
    std::array<double, count> v{};
    double deepest = std::numeric_limits<double>::max();  // lowest wetted zeta
};

// One triangle below the plane (a, b, c in plane coordinates, ordered so
// that their area vector points into the hull, as the mesh's faces do).
void addTriangle(const Vec3& a, const Vec3& b, const Vec3& c, Sums& sums) {
    const Vec3 S = 0.5 * (b - a).cross(c - a);
    const double nz = -S.z();  // n_z dA with n out of the hull
    const std::array<Vec3, 3> mid{0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)};
    auto integral = [&](auto f) { return nz / 3.0 * (f(mid[0]) + f(mid[1]) + f(mid[2])); };
    auto& v = sums.v;
    v[Sums::volume] += integral([](const Vec3& p) { return p.z(); });
    v[Sums::xiMoment] += integral([](const Vec3& p) { return p.x() * p.z(); });
    v[Sums::etaMoment] += integral([](const Vec3& p) { return p.y() * p.z(); });
    v[Sums::zetaMoment] += integral([](const Vec3& p) { return 0.5 * p.z() * p.z(); });
    v[Sums::waterplane] -= nz;
    v[Sums::xiFirst] -= integral([](const Vec3& p) { return p.x(); });
    v[Sums::etaFirst] -= integral([](const Vec3& p) { return p.y(); });
    v[Sums::xiSecond] -= integral([](const Vec3& p) { return p.x() * p.x(); });
    v[Sums::etaSecond] -= integral([](const Vec3& p) { return p.y() * p.y(); });
    v[Sums::wetted] += S.norm();
    sums.deepest = std::min({sums.deepest, a.z(), b.z(), c.z()});
}

// The part of triangle (a, b, c) with zeta <= 0, as one or two triangles.
void addClippedTriangle(const Vec3& a, const Vec3& b, const Vec3& c, Sums& sums) {
    const std::array<Vec3, 3> p{a, b, c};
    std::array<Vec3, 4> kept;
    int n = 0;
    for (int i = 0; i < 3; ++i) {
        const Vec3& u = p[i];
        const Vec3& w = p[(i + 1) % 3];
        if (u.z() <= 0) kept[n++] = u;
        if ((u.z() < 0 && w.z() > 0) || (u.z() > 0 && w.z() < 0)) kept[n++] = u + (w - u) * (u.z() / (u.z() - w.z()));
    }
    if (n >= 3) addTriangle(kept[0], kept[1], kept[2], sums);
    if (n == 4) addTriangle(kept[0], kept[2], kept[3], sums);
}

}  // namespace

HullHydrostatics hullHydrostatics(const PolyMesh& mesh, const std::vector<Index>& patches, const WaterPlane& plane,
                                  bool mirrorY) {
    const Vec3 up = plane.up.normalized();
    const Vec3 along = (Vec3::UnitX() - Vec3::UnitX().dot(up) * up).normalized();
    const Vec3 across = up.cross(along);
    auto toPlane = [&](const Vec3& x) {
        const Vec3 r = x - plane.point;
        return Vec3(r.dot(along), r.dot(across), r.dot(up));
    };

    Sums sums;
    const auto& points = mesh.points();
    std::vector<Vec3> polygon;
    for (Index p : patches) {
        const Patch& patch = mesh.patches()[p];
        for (Index f = patch.start; f < patch.start + patch.size; ++f) {
            if (mesh.owner()[f] >= mesh.nOwnedCells()) continue;  // a ghost's face: its owner rank counts it
            const auto face = mesh.faces()[f];
            for (int side = 0; side < (mirrorY ? 2 : 1); ++side) {
                // The mirror image keeps its area vector into the hull by reversing the order.
                polygon.clear();
                for (Index q : face) polygon.push_back(side ? Vec3(points[q].x(), -points[q].y(), points[q].z()) : points[q]);
                if (side) std::reverse(polygon.begin(), polygon.end());
                Vec3 centre = Vec3::Zero();
                for (auto& x : polygon) {
                    x = toPlane(x);
                    centre += x;
                }
                centre /= double(polygon.size());
                for (std::size_t i = 0; i < polygon.size(); ++i)
                    addClippedTriangle(centre, polygon[i], polygon[(i + 1) % polygon.size()], sums);
            }
        }
    }
    const auto& comm = mesh.communicator();
    for (double& v : sums.v) v = comm.sum(v);
    sums.deepest = comm.min(sums.deepest);

    const auto& v = sums.v;
    HullHydrostatics h;
    h.volume = v[Sums::volume];
    h.wettedArea = v[Sums::wetted];
    h.waterplaneArea = v[Sums::waterplane];
    if (h.volume <= 0) return h;
    const Vec3 buoyancy(v[Sums::xiMoment] / h.volume, v[Sums::etaMoment] / h.volume, v[Sums::zetaMoment] / h.volume);
    h.centreOfBuoyancy = plane.point + buoyancy.x() * along + buoyancy.y() * across + buoyancy.z() * up;
    h.keelDepth = -sums.deepest;
    h.keelToBuoyancy = buoyancy.z() - sums.deepest;
    if (h.waterplaneArea > 0) {
        const double xiF = v[Sums::xiFirst] / h.waterplaneArea, etaF = v[Sums::etaFirst] / h.waterplaneArea;
        h.centreOfFlotation = plane.point + xiF * along + etaF * across;
        h.transverseMetacentricRadius = (v[Sums::etaSecond] - h.waterplaneArea * etaF * etaF) / h.volume;
        h.longitudinalMetacentricRadius = (v[Sums::xiSecond] - h.waterplaneArea * xiF * xiF) / h.volume;
    }
    return h;
}

}  // namespace numels::mesh
