#include "StillWaterAlpha.hpp"

#include "fields/FieldStore.hpp"
#include "mesh/PolyMesh.hpp"
#include "registry/Registrar.hpp"

#include <algorithm>

namespace numels::boundary {

namespace {

// The area of the part of triangle (a, b, c) where the linear depth d > 0,
// the triangle's area being `area`.
double areaBelow(double da, double db, double dc, double area) {
    const int wet = (da > 0) + (db > 0) + (dc > 0);
    if (wet == 0) return 0.0;
    if (wet == 3) return area;
    // Sort so that the odd vertex (alone on its side) is first.
    double d0 = da, d1 = db, d2 = dc;
    if ((db > 0) != (da > 0) && (db > 0) != (dc > 0)) std::swap(d0, d1);
    else if ((dc > 0) != (da > 0) && (dc > 0) != (db > 0)) std::swap(d0, d2);
    // The corner triangle at the odd vertex: its share is t1 t2.
    const double corner = area * (d0 / (d0 - d1)) * (d0 / (d0 - d2));
    return d0 > 0 ? corner : area - corner;
}

}  // namespace

StillWaterAlpha::StillWaterAlpha(const fields::PatchContext& context, const Dict&)
    : fields::PatchField<double>(context), gravity_(context.fields.gravity("stillWaterAlpha")),
      flux_(&context.fields.faceScalar("phi")), below_(values_.size(), 0.0) {
    update(0.0);
    values_ = below_;
}

ParamSpec StillWaterAlpha::parameters() { return {}; }

void StillWaterAlpha::update(double) {
    const auto& points = mesh_.points();
    const auto& g = mesh_.geometry();
    const double gNorm = gravity_.g.norm();
    for (Index i = 0; i < size(); ++i) {
        const Index f = patch().start + i;
        const auto face = mesh_.faces()[f];
        // Depth below the level: gh / |g|, linear in x. A fan about the face
        // centre, as the face's area vector is made.
        const Vec3& centre = g.Cf[f];
        const double dc = gravity_.gh(centre) / gNorm;
        double wet = 0, total = 0;
        for (std::size_t k = 0; k < face.size(); ++k) {
            const Vec3& a = points[face[k]];
            const Vec3& b = points[face[(k + 1) % face.size()]];
            const double area = 0.5 * (a - centre).cross(b - centre).norm();
            wet += areaBelow(gravity_.gh(a) / gNorm, gravity_.gh(b) / gNorm, dc, area);
            total += area;
        }
        below_[i] = total > 0 ? std::clamp(wet / total, 0.0, 1.0) : (dc > 0 ? 1.0 : 0.0);
    }
}

void StillWaterAlpha::evaluate(std::span<const double> cellValues) {
    for (Index i = 0; i < size(); ++i) values_[i] = inflow(i) ? below_[i] : cellValues[faceCell(i)];
}

void StillWaterAlpha::valueCoeffs(std::span<double> internal, std::span<double> boundary) const {
    for (Index i = 0; i < size(); ++i) {
        const bool in = inflow(i);
        internal[i] = in ? 0.0 : 1.0;
        boundary[i] = in ? below_[i] : 0.0;
    }
}

void StillWaterAlpha::gradientCoeffs(std::span<double> internal, std::span<double> boundary) const {
    for (Index i = 0; i < size(); ++i) {
        const double delta = inflow(i) ? deltaCoeff(i) : 0.0;
        internal[i] = -delta;
        boundary[i] = delta * below_[i];
    }
}

namespace {
const registry::Registrar<fields::PatchField<double>, StillWaterAlpha> registerStillWater{
    "stillWaterAlpha",
    "far field: inflow alpha is the face's fraction below the still-water level (fixed in space), outflow zero gradient",
    StillWaterAlpha::parameters()};
}

}  // namespace numels::boundary
