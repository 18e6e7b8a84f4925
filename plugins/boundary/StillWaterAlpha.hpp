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
#include "fields/PatchField.hpp"
#include "mesh/Patch.hpp"

#include <vector>

namespace numels::fields {
struct Gravity;
}

namespace numels::boundary {

class StillWaterAlpha : public fields::PatchField<double> {
public:
    StillWaterAlpha(const fields::PatchContext& context, const Dict& dict);
    static ParamSpec parameters();
    void update(double time) override;
    void evaluate(std::span<const double> cellValues) override;
    void valueCoeffs(std::span<double> internal, std::span<double> boundary) const override;
    void gradientCoeffs(std::span<double> internal, std::span<double> boundary) const override;

private:
    bool inflow(Index i) const { return (*flux_)[patch().start + i] < 0.0; }
    const fields::Gravity& gravity_;
    const std::vector<double>* flux_;
    std::vector<double> below_;  ///< each face's fraction below the level
};

}  // namespace numels::boundary
