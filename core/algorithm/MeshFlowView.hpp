#pragma once
// The flow around a body as its force models read it (body::FlowView): the
// velocity (inertial) and the mixture density of the owned cell holding an
// inertial point, on whichever rank owns it (collective: every rank calls).
#include "Export.hpp"
#include "body/ForceModel.hpp"
#include "motion/MeshPlacement.hpp"

#include <vector>

namespace numels::mesh {
class PolyMesh;
}
namespace numels::fields {
template <class T> class CellField;
}

namespace numels::algorithm {

class NUMELS_API MeshFlowView : public body::FlowView {
public:
    MeshFlowView(const mesh::PolyMesh& mesh, const fields::CellField<Vec3>& U, const fields::CellField<double>& rho,
                 const motion::MeshPlacement& placement)
        : mesh_(mesh), U_(U), rho_(rho), placement_(placement) {}
    Vec3 velocity(const Vec3& point) const override;
    double density(const Vec3& point) const override;

private:
    /// The value of the owned cell holding the point, summed over the ranks (NaN outside the mesh).
    std::vector<double> sample(const Vec3& point, bool vector) const;
    const mesh::PolyMesh& mesh_;
    const fields::CellField<Vec3>& U_;
    const fields::CellField<double>& rho_;
    const motion::MeshPlacement& placement_;
};

}  // namespace numels::algorithm
