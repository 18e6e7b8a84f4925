#pragma once
// waveVelocity: the wave inlet's velocity, a fixed value: on each face the
// wave's velocity at the centroid of its wet part (inertial position, time
// of the update) times its wet fraction, so the water a face lets in is the
// wave's and the air above enters at rest. Inertial velocities, turned into
// mesh components on a moving mesh.
//   "inlet": {"alpha": "waveAlpha", "U": "waveVelocity", "p_rgh": "fixedFluxPressure"}
#include "FixedValue.hpp"

#include <vector>

namespace numels::waves {
class Wave;
}

namespace numels::boundary {

class WaveVelocity : public FixedValue<Vec3> {
public:
    WaveVelocity(const fields::PatchContext& context, const Dict& dict);
    static ParamSpec parameters() { return {}; }
    void update(double time) override;
    void evaluate(std::span<const Vec3>) override {}

private:
    const waves::Wave& wave_;
    std::vector<double> wet_;
    std::vector<Vec3> centroid_;
};

}  // namespace numels::boundary
