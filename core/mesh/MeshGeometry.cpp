#include "mesh/MeshGeometry.hpp"

#include "mesh/CompactList.hpp"

#include <cmath>

namespace numels::mesh {

void faceAreaAndCentre(const std::vector<Vec3>& points, std::span<const Index> face, Vec3& Sf, Vec3& Cf) {
    const std::size_t n = face.size();
    if (n == 3) {
        const Vec3& a = points[face[0]];
        const Vec3& b = points[face[1]];
        const Vec3& c = points[face[2]];
        Sf = 0.5 * (b - a).cross(c - a);
        Cf = (a + b + c) / 3.0;
        return;
    }
    Vec3 mean = Vec3::Zero();
    for (Index p : face) mean += points[p];
    mean /= static_cast<double>(n);

    Vec3 sumA = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& a = points[face[i]];
        const Vec3& b = points[face[(i + 1) % n]];
        sumA += 0.5 * (a - mean).cross(b - mean);
    }
    // Weight triangle centroids by their area magnitudes, as OpenFOAM's
    // primitiveMesh does, so that numels and checkMesh agree on warped faces.
    Vec3 sumAc = Vec3::Zero();
    double sumW = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& a = points[face[i]];
        const Vec3& b = points[face[(i + 1) % n]];
        const double wt = (a - mean).cross(b - mean).norm();
        sumAc += wt * (a + b + mean) / 3.0;
        sumW += wt;
    }
    Sf = sumA;
    Cf = sumW > 0 ? Vec3(sumAc / sumW) : mean;
}

Vec3 faceAreaMoment(const std::vector<Vec3>& points, std::span<const Index> face) {
    const std::size_t n = face.size();
    if (n == 3) {
        const Vec3& a = points[face[0]];
        const Vec3& b = points[face[1]];
        const Vec3& c = points[face[2]];
        return ((a + b + c) / 3.0).cross(0.5 * (b - a).cross(c - a));
    }
    Vec3 mean = Vec3::Zero();
    for (Index p : face) mean += points[p];
    mean /= static_cast<double>(n);
    // The triangles (a, b, mean) of faceAreaAndCentre: the neighbouring cell
    // and the adjacent faces share every edge of them, so the moments close.
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& a = points[face[i]];
        const Vec3& b = points[face[(i + 1) % n]];
        sum += ((a + b + mean) / 3.0).cross(0.5 * (a - mean).cross(b - mean));
    }
    return sum;
}

void MeshGeometry::compute(const std::vector<Vec3>& points, const CompactList& faces, const std::vector<Index>& owner,
                           const std::vector<Index>& neighbour, Index nCells, std::span<const Index> shiftedFaces,
                           std::span<const Vec3> shifts) {
    const Index nFaces = faces.size();
    const Index nInternal = static_cast<Index>(neighbour.size());
    std::vector<Vec3> shift;  // per internal face; zero but on cyclic faces
    if (!shiftedFaces.empty()) {
        shift.assign(nInternal, Vec3::Zero());
        for (std::size_t k = 0; k < shiftedFaces.size(); ++k) shift[shiftedFaces[k]] = shifts[k];
    }
    auto neighbourSideCentre = [&](Index f) { return shift.empty() ? Vec3(Cf[f]) : Vec3(Cf[f] + shift[f]); };
    Sf.assign(nFaces, Vec3::Zero());
    Cf.assign(nFaces, Vec3::Zero());
    magSf.assign(nFaces, 0.0);
    areaMoment.assign(nFaces, Vec3::Zero());
    for (Index f = 0; f < nFaces; ++f) {
        faceAreaAndCentre(points, faces[f], Sf[f], Cf[f]);
        magSf[f] = Sf[f].norm();
        areaMoment[f] = faceAreaMoment(points, faces[f]);
    }

    // Estimated cell centres: average of face centres.
    std::vector<Vec3> estimate(nCells, Vec3::Zero());
    std::vector<int> nCellFaces(nCells, 0);
    for (Index f = 0; f < nFaces; ++f) {
        estimate[owner[f]] += Cf[f];
        ++nCellFaces[owner[f]];
    }
    for (Index f = 0; f < nInternal; ++f) {
        estimate[neighbour[f]] += neighbourSideCentre(f);
        ++nCellFaces[neighbour[f]];
    }
    for (Index c = 0; c < nCells; ++c)
        if (nCellFaces[c] > 0) estimate[c] /= nCellFaces[c];

    // Pyramids on each face with the estimated centre as apex.
    V.assign(nCells, 0.0);
    C.assign(nCells, Vec3::Zero());
    auto addPyramid = [&](Index cell, Index f, const Vec3& centre, double sign) {
        const double pv = sign * Sf[f].dot(centre - estimate[cell]) / 3.0;
        V[cell] += pv;
        C[cell] += pv * (0.75 * centre + 0.25 * estimate[cell]);
    };
    for (Index f = 0; f < nFaces; ++f) addPyramid(owner[f], f, Cf[f], 1.0);
    for (Index f = 0; f < nInternal; ++f) addPyramid(neighbour[f], f, neighbourSideCentre(f), -1.0);
    for (Index c = 0; c < nCells; ++c) C[c] = std::abs(V[c]) > 0 ? Vec3(C[c] / V[c]) : estimate[c];

    w.assign(nFaces, 1.0);
    d.assign(nFaces, Vec3::Zero());
    for (Index f = 0; f < nInternal; ++f) {
        const Vec3 cNei = shift.empty() ? Vec3(C[neighbour[f]]) : Vec3(C[neighbour[f]] - shift[f]);
        // Absolute distances from the face plane: w stays in [0, 1] when a
        // centre lies beyond the plane (then dOwn or dNei is negative).
        const double dOwn = std::abs(Sf[f].dot(Cf[f] - C[owner[f]]));
        const double dNei = std::abs(Sf[f].dot(cNei - Cf[f]));
        const double sum = dOwn + dNei;
        w[f] = sum > 0 ? dNei / sum : 0.5;
        d[f] = cNei - C[owner[f]];
    }
    for (Index f = nInternal; f < nFaces; ++f) d[f] = Cf[f] - C[owner[f]];
}

}  // namespace numels::mesh
