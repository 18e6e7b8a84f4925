#pragma once
// waveAlpha: the wave inlet's volume fraction. Where the flux enters, alpha
// is the fraction of the face below the wave's surface (case.json "wave") at
// the face's inertial position and the time, from the face polygon cut by the
// surface, not 0/1 by the face centre; where it leaves, zero gradient. The
// faces' positions are inertial, so the same condition serves a domain that
// moves with a ship (DESIGN.md §2).
//   "inlet": {"alpha": "waveAlpha", "U": "waveVelocity", "p_rgh": "fixedFluxPressure"}
#include "InflowAlpha.hpp"

#include <vector>

namespace numels::waves {
class Wave;
}

namespace numels::boundary {

class WaveAlpha : public InflowAlpha {
public:
    WaveAlpha(const fields::PatchContext& context, const Dict& dict);
    static ParamSpec parameters() { return {}; }
    /// Each face's fraction below the wave's surface at the time, the inflow value.
    void update(double time) override;

private:
    const waves::Wave& wave_;
};

/// The wet part of each face of a patch below the wave's surface at time t:
/// fractions and inertial centroids (shared by waveAlpha and waveVelocity).
void waveWetParts(const mesh::PolyMesh& mesh, const mesh::Patch& patch, const fields::FieldStore& store,
                  const waves::Wave& wave, double t, std::vector<double>& fraction, std::vector<Vec3>* centroid);

}  // namespace numels::boundary
