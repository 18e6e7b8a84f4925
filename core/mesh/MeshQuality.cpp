#include "mesh/MeshQuality.hpp"

#include "mesh/PolyMesh.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>

namespace numels::mesh {

namespace {

constexpr double vSmall = 1e-300;  // OpenFOAM's VSMALL, ROOTVSMALL
constexpr double rootVSmall = 1e-150;
constexpr double closedThreshold = 1e-6;  // checkMesh's cell openness limit
constexpr std::size_t maxListed = 10;     // errors listed per kind before "and N more"
constexpr std::size_t maxWorstListed = 5;  // faces with n . d <= 0 named, the worst first

// A number for a message: 6 significant digits (std::to_string would print
// the volume of a small cell as 0.000000).
std::string show(double x) {
    std::ostringstream s;
    s << std::setprecision(6) << x;
    return s.str();
}

void addError(QualityReport& r, std::size_t& count, const std::string& message) {
    if (count < maxListed) r.errors.push_back(message);
    ++count;
}

void closeList(QualityReport& r, std::size_t count, const std::string& what) {
    if (count > maxListed) r.errors.push_back("... and " + std::to_string(count - maxListed) + " more " + what);
}

// checkMesh's skewness (primitiveMeshTools::faceSkewness): distance from the
// face centre to where the line between the cell centres crosses the face,
// over the distance from the face centre to the face's edge in that direction
// (at least 0.2 |d|). `d` runs from the owner centre to the neighbour centre;
// a boundary face takes the owner's mirror image as neighbour, d = 2 (n.Cpf) n,
// written as (n.Cpf) n with the floor doubled to 0.4 |d|.
double faceSkewness(const PolyMesh& mesh, Index f, const Vec3& cOwn, const Vec3& d, double floor) {
    const auto& g = mesh.geometry();
    const Vec3 cpf = g.Cf[f] - cOwn;
    const Vec3 sv = cpf - (g.Sf[f].dot(cpf) / (g.Sf[f].dot(d) + rootVSmall)) * d;
    const Vec3 svHat = sv / (sv.norm() + rootVSmall);
    double fd = floor * d.norm() + rootVSmall;
    for (Index p : mesh.faces()[f]) fd = std::max(fd, std::abs(svHat.dot(mesh.points()[p] - g.Cf[f])));
    return sv.norm() / fd;
}

// The directions the mesh resolves (polyMesh::geometricD): a direction
// carrying a fraction above 1e-6 of the summed |Sf| components of the empty
// patches is not one of them.
Vec3 meshDirections(const PolyMesh& mesh) {
    const auto& g = mesh.geometry();
    Vec3 emptyDir = Vec3::Zero();
    for (const auto& p : mesh.patches())
        if (p.type == PatchType::empty)
            for (Index f = p.start; f < p.start + p.size; ++f) emptyDir += g.Sf[f].cwiseAbs();
    Vec3 solution = Vec3::Ones();
    if (emptyDir.norm() > 0) {
        emptyDir.normalize();
        for (int k = 0; k < 3; ++k)
            if (emptyDir[k] > 1e-6) solution[k] = 0;
    }
    return solution;
}

std::string showPoint(const Vec3& x) { return "(" + show(x.x()) + ", " + show(x.y()) + ", " + show(x.z()) + ")"; }

// The faces a cell centre is on or beyond: n . (C_f - C_P) <= 0 for the
// owner, n . (C_N - C_f) <= 0 for the neighbour (their sum is n . (C_N - C_P)).
// One error with the count, then the worst faces by n . d / |d|.
void checkNormalDistances(const PolyMesh& mesh, QualityReport& r) {
    const auto& g = mesh.geometry();
    struct Bad {
        double ratio, nd;
        Index face, cell;
    };
    std::vector<Bad> bad;
    for (Index f = 0; f < mesh.nFaces(); ++f) {
        if (g.magSf[f] < vSmall) continue;  // reported as a zero-area face
        const Vec3 n = g.Sf[f] / g.magSf[f];
        const Vec3 dOwn = g.Cf[f] - g.C[mesh.owner()[f]];
        double nd = n.dot(dOwn), magD = dOwn.norm();
        Index cell = mesh.owner()[f];
        if (f < mesh.nInternalFaces()) {
            const Vec3 dNei = g.d[f] - dOwn;  // C_N - C_f, the shift of a cyclic face taken out
            if (n.dot(dNei) < nd) {
                nd = n.dot(dNei);
                magD = dNei.norm();
                cell = mesh.neighbour()[f];
            }
        }
        if (nd <= 0) bad.push_back({nd / (magD + rootVSmall), nd, f, cell});
    }
    r.nNonPositiveNormalDistance = static_cast<Index>(bad.size());
    if (bad.empty()) return;
    std::sort(bad.begin(), bad.end(), [](const Bad& a, const Bad& b) { return a.ratio < b.ratio; });
    // One error, the faces on lines of their own below it.
    std::string message = std::to_string(bad.size()) +
                          " face(s) with a cell centre on or beyond the face plane (n.d <= 0: inverted, non-convex "
                          "or badly warped cells), worst first:";
    for (std::size_t i = 0; i < std::min(bad.size(), maxWorstListed); ++i) {
        const Bad& b = bad[i];
        const bool internal = b.face < mesh.nInternalFaces();
        message += "\n    face " + std::to_string(b.face) + " at " + showPoint(g.Cf[b.face]) + " (" +
                   (internal ? "internal" : "patch " + mesh.patches()[mesh.patchOfFace(b.face)].name) +
                   "): n.d = " + show(b.nd) + " from the centre of cell " + std::to_string(b.cell) + " at " +
                   showPoint(g.C[b.cell]);
    }
    if (bad.size() > maxWorstListed) message += "\n    ... and " + std::to_string(bad.size() - maxWorstListed) + " more";
    r.errors.push_back(message);
}

}  // namespace

QualityReport checkQuality(const PolyMesh& mesh) {
    QualityReport r;
    const auto& g = mesh.geometry();
    r.nPoints = mesh.nPoints();
    r.nFaces = mesh.nFaces();
    r.nInternalFaces = mesh.nInternalFaces();
    r.nCells = mesh.nCells();
    for (const auto& p : mesh.patches()) r.patchFaces.emplace_back(p.name, p.size);
    for (const auto& c : mesh.cyclic().pairs) {
        std::ostringstream line;
        line << c.first << " <-> " << c.second << ": " << c.nFaces << " faces, translation (" << c.translation.x()
             << ", " << c.translation.y() << ", " << c.translation.z() << ")";
        r.cyclicPairs.push_back(line.str());
    }

    std::size_t nBadVolume = 0, nOpen = 0, nUnused = 0;
    for (Index c = 0; c < mesh.nCells(); ++c) {
        r.totalVolume += g.V[c];
        if (!(g.V[c] > 0))
            addError(r, nBadVolume, "cell " + std::to_string(c) + " has " + (g.V[c] < 0 ? "negative" : "zero") +
                                        " volume " + show(g.V[c]) + " (inverted or degenerate cell)");
    }
    closeList(r, nBadVolume, "cells with zero or negative volume");

    std::size_t nZeroArea = 0;
    for (Index f = 0; f < mesh.nFaces(); ++f)
        if (g.magSf[f] < vSmall) addError(r, nZeroArea, "face " + std::to_string(f) + " has zero area");
    closeList(r, nZeroArea, "faces with zero area");
    checkNormalDistances(mesh, r);

    // The boundary must be closed: its area vectors sum to zero.
    Vec3 sumBoundary = Vec3::Zero();
    double sumMagBoundary = 0;
    for (Index f = mesh.nInternalFaces(); f < mesh.nFaces(); ++f) {
        sumBoundary += g.Sf[f];
        sumMagBoundary += g.magSf[f];
    }
    const Vec3 boundaryOpenness = sumBoundary / (sumMagBoundary + vSmall);
    if (boundaryOpenness.cwiseAbs().maxCoeff() > closedThreshold)
        r.errors.push_back("the boundary is open: its area vectors sum to " + show(sumBoundary.norm()) +
                           " of " + show(sumMagBoundary) + " (a hole in the boundary?)");

    // Closedness and aspect ratio from the faces of each cell.
    std::vector<Vec3> sumClosed(mesh.nCells(), Vec3::Zero()), sumMag(mesh.nCells(), Vec3::Zero());
    for (Index f = 0; f < mesh.nFaces(); ++f) {
        sumClosed[mesh.owner()[f]] += g.Sf[f];
        sumMag[mesh.owner()[f]] += g.Sf[f].cwiseAbs();
        if (f < mesh.nInternalFaces()) {
            sumClosed[mesh.neighbour()[f]] -= g.Sf[f];
            sumMag[mesh.neighbour()[f]] += g.Sf[f].cwiseAbs();
        }
    }
    // As checkMesh (primitiveMeshTools::cellClosedness): openness per
    // component; aspect ratio as the largest over the smallest summed |Sf|
    // component of the resolved directions, and in 3-D at least the ratio
    // of the cell's area to that of a cube of its volume.
    const Vec3 solution = meshDirections(mesh);
    const int nDims = static_cast<int>(solution.sum());
    for (Index c = 0; c < mesh.nCells(); ++c) {
        double openness = 0;
        for (int k = 0; k < 3; ++k)
            openness = std::max(openness, std::abs(sumClosed[c][k]) / (sumMag[c][k] + rootVSmall));
        if (openness > closedThreshold)
            addError(r, nOpen, "cell " + std::to_string(c) + " is open: its face area vectors sum to " +
                                   show(sumClosed[c].norm()) + " (openness " + show(openness) +
                                   ", limit 1e-6)");
        double minS = std::numeric_limits<double>::max(), maxS = -minS;
        for (int k = 0; k < 3; ++k)
            if (solution[k] > 0) {
                minS = std::min(minS, sumMag[c][k]);
                maxS = std::max(maxS, sumMag[c][k]);
            }
        double ratio = nDims > 0 ? maxS / (minS + rootVSmall) : 0.0;
        // An inverted cell is reported as such; checkMesh's 1e-150 floor on
        // its volume would only give it an absurd aspect ratio.
        if (nDims == 3 && g.V[c] > 0) ratio = std::max(ratio, sumMag[c].sum() / 6.0 / std::pow(g.V[c], 2.0 / 3.0));
        r.maxAspectRatio = std::max(r.maxAspectRatio, ratio);
    }
    closeList(r, nOpen, "open cells");

    std::vector<char> used(mesh.nPoints(), 0);
    for (Index p : mesh.faces().items()) used[p] = 1;
    for (Index p : mesh.cyclic().neighbourPoints.items()) used[p] = 1;
    for (Index p = 0; p < mesh.nPoints(); ++p)
        if (!used[p]) addError(r, nUnused, "point " + std::to_string(p) + " is used by no face");
    closeList(r, nUnused, "unused points");

    // Non-orthogonality over internal faces; the average is checkMesh's:
    // the angle of the mean cosine, not the mean angle.
    double sumCos = 0;
    for (Index f = 0; f < mesh.nInternalFaces(); ++f) {
        const Vec3& d = g.d[f];
        const double cosA = d.dot(g.Sf[f]) / (d.norm() * g.magSf[f] + rootVSmall);
        sumCos += cosA;
        const double angle = std::acos(std::clamp(cosA, -1.0, 1.0)) * 180.0 / std::numbers::pi;
        if (angle > r.maxNonOrthogonality) {
            r.maxNonOrthogonality = angle;
            r.nonOrthogonalFace = f;
        }
    }
    if (mesh.nInternalFaces() > 0)
        r.averageNonOrthogonality =
            std::acos(std::clamp(sumCos / mesh.nInternalFaces(), -1.0, 1.0)) * 180.0 / std::numbers::pi;

    for (Index f = 0; f < mesh.nFaces(); ++f) {
        const Vec3& cOwn = g.C[mesh.owner()[f]];
        double skew;
        if (f < mesh.nInternalFaces()) {
            skew = faceSkewness(mesh, f, cOwn, g.d[f], 0.2);
        } else {
            const Vec3 n = g.Sf[f] / (g.magSf[f] + rootVSmall);
            skew = faceSkewness(mesh, f, cOwn, Vec3(n * n.dot(g.Cf[f] - cOwn)), 0.4);
        }
        if (skew > r.maxSkewness) {
            r.maxSkewness = skew;
            r.skewestFace = f;
        }
    }
    return r;
}

void printQuality(const QualityReport& r, std::ostream& out) {
    out << "Mesh\n"
        << "  points:          " << r.nPoints << '\n'
        << "  faces:           " << r.nFaces << " (" << r.nInternalFaces << " internal)\n"
        << "  cells:           " << r.nCells << '\n'
        << "  patches:\n";
    for (const auto& [name, n] : r.patchFaces) out << "    " << std::left << std::setw(24) << name << n << " faces\n";
    if (!r.cyclicPairs.empty()) out << "  cyclic pairs (internal faces now):\n";
    for (const auto& c : r.cyclicPairs) out << "    " << c << '\n';
    out << std::setprecision(8) << "  total volume:    " << r.totalVolume << " m3\n"
        << std::setprecision(4) << "  non-orthogonality: max " << r.maxNonOrthogonality << " deg, average "
        << r.averageNonOrthogonality << " deg\n"
        << "  max skewness:    " << r.maxSkewness << '\n'
        << "  max aspect ratio: " << r.maxAspectRatio << '\n'
        << "  faces with n.d <= 0: " << r.nNonPositiveNormalDistance << '\n';
    if (r.errors.empty()) {
        out << "Mesh OK.\n";
    } else {
        out << "Mesh has " << r.errors.size() << " error(s):\n";
        for (const auto& e : r.errors) out << "  " << e << '\n';
    }
}

}  // namespace numels::mesh
