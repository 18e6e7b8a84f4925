#include "LineCrossing.hpp"

#include "fields/CellTetrahedra.hpp"
#include "mesh/PolyMesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace numels::functions {

namespace {

// The tie-break shift of a line that lies in a face plane: any vector no mesh
// face is likely to be normal to.
const Vec3 nudge = Vec3(0.3170, 0.5521, 0.7712).normalized();

// The interval [l0, l1] of the line inside tetrahedron t (empty if l0 >= l1).
std::pair<double, double> insideInterval(const fields::Tetrahedron& t, const Vec3& p, const Vec3& u) {
    const std::array<Vec3, 4> v{t.a, t.b, t.c, t.d};
    const double size = std::max({(t.b - t.a).norm(), (t.c - t.a).norm(), (t.d - t.a).norm()});
    double l0 = -std::numeric_limits<double>::infinity(), l1 = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k) {
        // The face opposite vertex k, its normal pointing away from v[k].
        const Vec3& a = v[(k + 1) % 4];
        Vec3 n = (v[(k + 2) % 4] - a).cross(v[(k + 3) % 4] - a);
        if (n.dot(v[k] - a) > 0) n = -n;
        const double magN = n.norm();
        if (magN == 0) return {0.0, 0.0};  // a flat tetrahedron holds no length
        const double rate = n.dot(u), offset = n.dot(p - a);  // distance = offset + l rate (times |n|)
        if (std::abs(rate) <= 1e-12 * magN) {
            // Parallel to the face: wholly inside or outside it; in its plane,
            // the nudge decides.
            const bool inPlane = std::abs(offset) <= 1e-12 * magN * size;
            if (inPlane ? n.dot(nudge) > 0 : offset > 0) return {0.0, 0.0};
            continue;
        }
        const double l = -offset / rate;
        if (rate > 0)
            l1 = std::min(l1, l);
        else
            l0 = std::max(l0, l);
    }
    return {l0, l1};
}

}  // namespace

LineCrossing crossCells(const mesh::PolyMesh& mesh, const Vec3& point, const Vec3& direction) {
    const auto& g = mesh.geometry();
    LineCrossing crossing;
    crossing.lowest = std::numeric_limits<double>::infinity();
    std::vector<fields::Tetrahedron> tets;
    for (Index c = 0; c < mesh.nOwnedCells(); ++c) {
        // Only cells whose bounding sphere about C the line meets.
        double radius = 0;
        for (Index f : mesh.cellFaces()[c])
            for (Index p : mesh.facePoints(f, c)) radius = std::max(radius, (mesh.points()[p] - g.C[c]).norm());
        const Vec3 r = g.C[c] - point;
        if ((r - r.dot(direction) * direction).norm() > radius * (1 + 1e-9)) continue;
        fields::cellTetrahedra(mesh, c, tets);
        double length = 0;
        for (const auto& t : tets) {
            const auto [l0, l1] = insideInterval(t, point, direction);
            if (l1 <= l0) continue;
            length += l1 - l0;
            crossing.lowest = std::min(crossing.lowest, l0);
        }
        if (length > 0) crossing.pieces.push_back({c, length});
    }
    crossing.hitsMesh = !crossing.pieces.empty();
    if (!crossing.hitsMesh) crossing.lowest = 0;
    return crossing;
}

}  // namespace numels::functions
