#pragma once
// pressureInletOutletVelocity: the velocity on a patch where the pressure is
// given (an atmosphere): zero gradient where the flux leaves; where it
// enters, the normal component from the cell and no tangential velocity
// (or `tangentialVelocity`), so air drawn in comes straight in.
//   "atmosphere": {"U": "pressureInletOutletVelocity"}
#include "fields/PatchField.hpp"

#include <vector>

namespace numels::boundary {

class PressureInletOutletVelocity : public fields::PatchField<Vec3> {
public:
    PressureInletOutletVelocity(const fields::PatchContext& context, const Dict& dict);
    static ParamSpec parameters();
    void evaluate(std::span<const Vec3> cellValues) override;
    void valueCoeffs(std::span<Vec3> internal, std::span<Vec3> boundary) const override;
    void gradientCoeffs(std::span<Vec3> internal, std::span<Vec3> boundary) const override;

private:
    bool inflow(Index i) const;
    Vec3 normal(Index i) const;
    Vec3 tangential_;
    const std::vector<double>* flux_;
};

}  // namespace numels::boundary
