#pragma once
// The cell vector whose face-normal components best match given face values
// (OpenFOAM's fvc::reconstruct): for face fluxes q_f = a_f . S_f,
//     [ sum_f S_f S_f^T / |S_f| ] a_P = sum_f S_f q_f / |S_f|,
// exact for a uniform vector on any polyhedral cell. A balanced-force
// pressure correction takes the cell velocity from the face accelerations
// this way, so that gravity and the pressure gradient that holds it cancel
// in the cells exactly as they do on the faces.
// The tensor is inverted once; empty patches (2-D cases) keep it regular and
// give zero in their direction.
#include "Export.hpp"
#include "Types.hpp"

#include <span>
#include <vector>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::fvm {

class NUMELS_API FaceReconstruction {
public:
    explicit FaceReconstruction(const mesh::PolyMesh& mesh);

    /// a_P from q_f on every face (internal and boundary; empty faces ignored).
    void reconstruct(std::span<const double> faceFlux, std::span<Vec3> cellVector) const;

private:
    const mesh::PolyMesh& mesh_;
    std::vector<Mat3> inverse_;
    std::vector<char> skip_;  ///< boundary faces on empty patches
};

}  // namespace numels::fvm
