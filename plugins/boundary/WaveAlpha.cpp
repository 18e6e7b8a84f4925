#include "WaveAlpha.hpp"

#include "WetFaceArea.hpp"
#include "fields/FieldStore.hpp"
#include "mesh/PolyMesh.hpp"
#include "motion/MeshPlacement.hpp"
#include "registry/Registrar.hpp"
#include "waves/Wave.hpp"

namespace numels::boundary {

void waveWetParts(const mesh::PolyMesh& mesh, const mesh::Patch& patch, const fields::FieldStore& store,
                  const waves::Wave& wave, double t, std::vector<double>& fraction, std::vector<Vec3>* centroid) {
    const auto& placement = store.placement();
    const auto depth = [&](const Vec3& x) { return wave.elevation(x, t) - wave.heightAboveStillWater(x); };
    std::vector<Vec3> corners;
    for (Index i = 0; i < patch.size; ++i) {
        const Index f = patch.start + i;
        corners.clear();
        for (Index v : mesh.faces()[f]) corners.push_back(placement.toInertialPoint(mesh.points()[v]));
        const WetPart wet = wetPart(corners, placement.toInertialPoint(mesh.geometry().Cf[f]), depth);
        fraction[i] = wet.fraction;
        if (centroid) (*centroid)[i] = wet.centroid;
    }
}

WaveAlpha::WaveAlpha(const fields::PatchContext& context, const Dict&)
    : InflowAlpha(context), wave_(context.fields.wave("waveAlpha")) {
    update(0.0);
    values_ = inflow_;
}

void WaveAlpha::update(double time) { waveWetParts(mesh_, patch(), fields_, wave_, time, inflow_, nullptr); }

namespace {
const registry::Registrar<fields::PatchField<double>, WaveAlpha> registerWaveAlpha{
    "waveAlpha",
    "wave inlet: inflow alpha is the face's fraction below the wave's surface (case.json wave), outflow zero gradient",
    WaveAlpha::parameters()};
}

}  // namespace numels::boundary
