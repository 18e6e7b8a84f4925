#include "WaveVelocity.hpp"

#include "WaveAlpha.hpp"
#include "fields/FieldStore.hpp"
#include "motion/MeshPlacement.hpp"
#include "registry/Registrar.hpp"
#include "waves/Wave.hpp"

namespace numels::boundary {

WaveVelocity::WaveVelocity(const fields::PatchContext& context, const Dict&)
    : FixedValue<Vec3>(context, Vec3::Zero()), wave_(context.fields.wave("waveVelocity")), wet_(values_.size()),
      centroid_(values_.size()) {
    update(0.0);
}

void WaveVelocity::update(double time) {
    waveWetParts(mesh_, patch(), fields_, wave_, time, wet_, &centroid_);
    const auto& placement = fields_.placement();
    for (Index i = 0; i < size(); ++i)
        values_[i] = placement.toMeshVector(wet_[i] * wave_.velocity(centroid_[i], time));
}

namespace {
const registry::Registrar<fields::PatchField<Vec3>, WaveVelocity> registerWaveVelocity{
    "waveVelocity", "wave inlet: the wave's velocity at each face's wet part times its wet fraction (case.json wave)",
    WaveVelocity::parameters()};
}

}  // namespace numels::boundary
