#include "fields/CellLocator.hpp"

#include "mesh/PolyMesh.hpp"

namespace numels::fields {

namespace {
bool inside(const mesh::PolyMesh& mesh, Index c, const Vec3& x, Index& across) {
    const auto& g = mesh.geometry();
    double worst = 0;
    across = -1;
    for (Index f : mesh.cellFaces()[c]) {
        const double sign = mesh.owner()[f] == c ? 1.0 : -1.0;
        const double out = sign * g.Sf[f].dot(x - mesh.faceCentre(f, c)) / g.magSf[f];
        if (out > worst) {
            worst = out;
            across = f;
        }
    }
    return worst <= 1e-12 * std::cbrt(std::abs(g.V[c]));
}
}  // namespace

bool cellContains(const mesh::PolyMesh& mesh, Index c, const Vec3& x) {
    Index across;
    return inside(mesh, c, x, across);
}

Index findCell(const mesh::PolyMesh& mesh, const Vec3& x) {
    const auto& C = mesh.geometry().C;
    Index best = 0;
    double bestDistance = 1e300;
    for (Index c = 0; c < mesh.nCells(); ++c) {
        const double d = (C[c] - x).squaredNorm();
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    Index c = best;
    for (Index walk = 0; walk < mesh.nCells(); ++walk) {
        Index across;
        if (inside(mesh, c, x, across)) return c;
        // Beyond a boundary face, or beyond a cyclic one (outside the period).
        if (across >= mesh.nInternalFaces() || mesh.cyclicIndex(across) >= 0) return -1;
        c = mesh.owner()[across] == c ? mesh.neighbour()[across] : mesh.owner()[across];
    }
    return -1;
}

}  // namespace numels::fields
