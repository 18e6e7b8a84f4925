#pragma once
// fixedValue: a given value on every face of the patch (Dirichlet).
//   "inlet": {"alpha": {"type": "fixedValue", "value": 1}}
// A vector is inertial: on a moving mesh it is turned into mesh components
// at every update (an inflow stays the same in space as the mesh rolls).
#include "fields/PatchField.hpp"

namespace numels::boundary {

template <class T> class FixedValue : public fields::PatchField<T> {
public:
    FixedValue(const fields::PatchContext& context, const Dict& dict);
    static ParamSpec parameters();
    void update(double time) override;
    void evaluate(std::span<const T> cellValues) override;
    void valueCoeffs(std::span<T> internal, std::span<T> boundary) const override;
    void gradientCoeffs(std::span<T> internal, std::span<T> boundary) const override;
    bool fixesValue() const override { return true; }

protected:
    FixedValue(const fields::PatchContext& context, const T& value);
    T value_;  ///< as given (inertial for a vector); values_ holds the faces' values in mesh components
};

}  // namespace numels::boundary
