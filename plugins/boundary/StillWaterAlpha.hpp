#pragma once
// stillWaterAlpha: the far field of a body-attached mesh (DESIGN.md §2).
// Where the flux enters, alpha is the fraction of the face below the still
// water level (physics.referenceLevel, fixed in space: the run's gravity
// carries it into mesh coordinates as the mesh moves), from the face polygon
// cut by that plane, not 0/1 by the face centre; where it leaves, zero
// gradient. With p_rgh fixed at 0 there, the water that comes in is still
// water under its hydrostatic pressure.
//   "farField": {"alpha": "stillWaterAlpha", "p_rgh": {"type": "fixedValue", "value": 0},
//                "U": "pressureInletOutletVelocity"}
#include "InflowAlpha.hpp"

namespace numels::fields {
struct Gravity;
}

namespace numels::boundary {

class StillWaterAlpha : public InflowAlpha {
public:
    StillWaterAlpha(const fields::PatchContext& context, const Dict& dict);
    static ParamSpec parameters();
    /// Each face's fraction below the level, the inflow value.
    void update(double time) override;

private:
    const fields::Gravity& gravity_;
};

}  // namespace numels::boundary
