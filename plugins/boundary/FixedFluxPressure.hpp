#pragma once
// fixedFluxPressure: the normal gradient of p_rgh that makes the flux the
// projection gives a face equal to the velocity condition's. The projection
// takes the predicted flux from U's own boundary values and puts gravity on
// the faces (PressureCorrector, balanced force), so the gradient is the one
// that cancels the face gravity, snGrad(p_rgh) = -gh_f snGrad(rho): zero where
// alpha has no normal gradient at the wall, which is what a wall with water
// standing against it needs. For walls, moving or not.
//   "walls": {"p_rgh": "fixedFluxPressure", "U": "noSlip", "alpha": "zeroGradient"}
#include "fields/PatchField.hpp"

#include <vector>

namespace numels::boundary {

class FixedFluxPressure : public fields::PatchField<double> {
public:
    FixedFluxPressure(const fields::PatchContext& context, const Dict& dict);
    static ParamSpec parameters() { return {}; }
    void evaluate(std::span<const double> cellValues) override;
    void valueCoeffs(std::span<double> internal, std::span<double> boundary) const override;
    void gradientCoeffs(std::span<double> internal, std::span<double> boundary) const override;

private:
    double gradient(Index i) const;
    const std::vector<double>& bodyForce_;  ///< gh_f snGrad(rho) |S_f| over all faces
};

}  // namespace numels::boundary
