#include "fields/CellTetrahedra.hpp"

#include "mesh/PolyMesh.hpp"

#include <cmath>

namespace numels::fields {

void cellTetrahedra(const mesh::PolyMesh& mesh, Index cell, std::vector<Tetrahedron>& tets) {
    tets.clear();
    const Vec3& apex = mesh.geometry().C[cell];
    for (Index f : mesh.cellFaces()[cell]) {
        // A face's points turn about Sf, which points out of the owner: the
        // owner's tetrahedra (C, Cf, p_k, p_k+1) are right-handed, the
        // neighbour's take the points the other way round.
        const auto face = mesh.facePoints(f, cell);
        const Vec3 centre = mesh.faceCentre(f, cell);
        const bool owner = mesh.owner()[f] == cell;
        const std::size_t m = face.size();
        for (std::size_t k = 0; k < m; ++k) {
            const Vec3& p = mesh.points()[face[k]];
            const Vec3& q = mesh.points()[face[(k + 1) % m]];
            tets.push_back(owner ? Tetrahedron{apex, centre, p, q} : Tetrahedron{apex, centre, q, p});
        }
    }
}

void tetrahedronSamplePoints(std::span<const Tetrahedron> tets, int n, std::vector<Vec3>& points,
                             std::vector<double>& weights) {
    points.clear();
    weights.clear();
    for (const Tetrahedron& t : tets) {
        const double volume = std::abs(t.signedVolume());
        const std::size_t first = weights.size();
        double sum = 0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                for (int l = 0; l < n; ++l) {
                    const double u = (i + 0.5) / n, v = (j + 0.5) / n, w = (l + 0.5) / n;
                    points.push_back(t.a + u * (t.b - t.a) + u * v * (t.c - t.b) + u * v * w * (t.d - t.c));
                    const double weight = u * u * v;  // the Jacobian of the collapsed cube
                    weights.push_back(weight);
                    sum += weight;
                }
        for (std::size_t s = first; s < weights.size(); ++s) weights[s] *= volume / sum;
    }
}

}  // namespace numels::fields
