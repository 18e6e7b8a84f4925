#include "motion/MeshMotion.hpp"

#include "registry/Registrar.hpp"
#include "registry/RegistryImpl.hpp"

template class numels::registry::Registry<numels::motion::MeshMotion>;

namespace numels::motion {

namespace {

/// `fixed`: the mesh stays where it was built.
class FixedMotion : public MeshMotion {
public:
    FixedMotion(const MeshMotionContext&, const Dict&) {}
    MeshPlacement at(double) const override { return {}; }
};

const registry::Registrar<MeshMotion, FixedMotion> registerFixed{"fixed", "the mesh at rest (the default)", ParamSpec{}};

}  // namespace

std::unique_ptr<MeshMotion> makeMeshMotion(const Dict& caseDict) {
    const Dict motion = caseDict.has("motion") ? caseDict.sub("motion") : Dict::fromJson("fixed", "(default)");
    return registry::Registry<MeshMotion>::instance().create({}, motion);
}

}  // namespace numels::motion
