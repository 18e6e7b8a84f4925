#pragma once
// One component of a vector field's boundary condition, seen as a scalar
// condition, so that the scalar operators (Laplacian, gradient) serve each
// component of the velocity. It reads the vector condition's face values and
// coefficients; the vector field is evaluated first (CellField<Vec3>::correctBoundary).
#include "Export.hpp"
#include "fields/CellField.hpp"
#include "fields/PatchField.hpp"

namespace numels::fields {

class NUMELS_API ComponentPatchField : public PatchField<double> {
public:
    ComponentPatchField(const PatchContext& context, const PatchField<Vec3>& vector, int component);
    void evaluate(std::span<const double> cellValues) override;
    void valueCoeffs(std::span<double> internal, std::span<double> boundary) const override;
    void gradientCoeffs(std::span<double> internal, std::span<double> boundary) const override;
    bool fixesValue() const override { return vector_.fixesValue(); }

private:
    const PatchField<Vec3>& vector_;
    int component_;
};

/// Make `scalar` (the component field) carry component k of `vector`'s conditions.
NUMELS_API void attachComponentBoundary(CellField<double>& scalar, const CellField<Vec3>& vector, int component,
                                        const FieldStore& store);

}  // namespace numels::fields
