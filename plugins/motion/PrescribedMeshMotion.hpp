#pragma once
// motion `prescribed`: the mesh moves as given functions of time, one per
// degree of freedom of its reference point `centre` (mesh coordinates):
// surge, sway, heave [m] and roll, pitch, yaw [deg] (z-y'-x''), each a sine,
// a constant velocity or a table (body/PrescribedMotion.hpp). A tank in
// forced oscillation, a wedge entering at constant speed, a towed hull:
//   "motion": {"type": "prescribed", "centre": [0.5, 0.3, 0],
//              "sway": {"type": "sine", "amplitude": 0.01, "period": 1.2},
//              "roll": {"type": "sine", "amplitude": 4, "period": 1.2}}
#include "body/PrescribedMotion.hpp"
#include "motion/MeshMotion.hpp"

namespace numels::motion {

class PrescribedMeshMotion : public MeshMotion {
public:
    PrescribedMeshMotion(const MeshMotionContext& context, const Dict& dict);
    static ParamSpec parameters();
    MeshPlacement at(double t) const override;

private:
    body::PrescribedMotion motion_;
    body::RigidBodyState start_;
};

}  // namespace numels::motion
