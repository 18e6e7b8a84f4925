#include "NoSlip.hpp"

#include "fields/FieldStore.hpp"
#include "mesh/PolyMesh.hpp"
#include "motion/MeshPlacement.hpp"
#include "registry/Registrar.hpp"

namespace numels::boundary {

void NoSlip::evaluate(std::span<const Vec3>) {
    const auto& placement = fields_.placement();
    const Index start = patch().start;
    for (Index i = 0; i < size(); ++i)
        values_[i] = placement.moving ? placement.gridVelocity(mesh_.geometry().Cf[start + i]) : Vec3::Zero();
}

namespace {
const registry::Registrar<fields::PatchField<Vec3>, NoSlip> registerNoSlip{
    "noSlip", "wall: the velocity of the wall (zero at rest, the grid's on a moving mesh)", NoSlip::parameters()};
}
}  // namespace numels::boundary
