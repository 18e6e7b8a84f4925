#pragma once
// The quality report of `numels check` (the figures of OpenFOAM's checkMesh):
// counts, total volume, non-orthogonality, skewness, aspect ratio, and the
// errors that stop a run: zero or negative volumes, open cells, unused points,
// and faces a cell centre is on or beyond: n . d <= 0, with n = S_f / |S_f| and,
// per side of the face, d = C_f - C_P (owner; every boundary face) or C_N - C_f
// (neighbour), so that n . (C_N - C_P) <= 0 (90 degrees or more
// non-orthogonal) is among them. There the normal-gradient coefficient
// 1 / (n . d) is only its floor (NormalDistance) and upwinding has no sense;
// checkMesh calls the like "non-orthogonality errors" and "face pyramid" errors.
#include "Export.hpp"
#include "Types.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace numels::mesh {

class PolyMesh;

struct NUMELS_API QualityReport {
    Index nPoints = 0, nFaces = 0, nInternalFaces = 0, nCells = 0;
    std::vector<std::pair<std::string, Index>> patchFaces;  ///< name, face count
    std::vector<std::string> cyclicPairs;                    ///< "left <-> right: n faces, translation (..)"
    double totalVolume = 0;
    double maxNonOrthogonality = 0;      ///< degrees, over internal faces
    double averageNonOrthogonality = 0;  ///< degrees
    double maxSkewness = 0;              ///< checkMesh's normalised face skewness
    double maxAspectRatio = 0;           ///< checkMesh's cell aspect ratio
    Index nonOrthogonalFace = -1, skewestFace = -1;
    Index nNonPositiveNormalDistance = 0;  ///< faces with a cell centre on or beyond them (n . d <= 0)
    std::vector<std::string> errors;  ///< each names the cell, face or point
};

NUMELS_API QualityReport checkQuality(const PolyMesh& mesh);
NUMELS_API void printQuality(const QualityReport& report, std::ostream& out);

}  // namespace numels::mesh
