#pragma once
// The boundary values of a field the solver derives from others (rho and mu
// from alpha, p from p_rgh): set by its owner, never chosen in case.json, so
// not registered in the `boundary` family. As a Dirichlet condition for the
// operators that read it (a Laplacian, a gradient).
#include "fields/PatchField.hpp"

namespace numels::fields {

template <class T> class CalculatedPatchField : public PatchField<T> {
public:
    explicit CalculatedPatchField(const PatchContext& context) : PatchField<T>(context) {}

    /// The face values, written by the owner of the field.
    std::span<T> faceValues() { return this->values_; }

    void evaluate(std::span<const T>) override {}
    void valueCoeffs(std::span<T> internal, std::span<T> boundary) const override {
        for (Index i = 0; i < this->size(); ++i) {
            internal[i] = zeroValue<T>();
            boundary[i] = this->values_[i];
        }
    }
    void gradientCoeffs(std::span<T> internal, std::span<T> boundary) const override {
        for (Index i = 0; i < this->size(); ++i) {
            const double delta = this->deltaCoeff(i);
            if constexpr (std::is_same_v<T, double>) internal[i] = -delta;
            else internal[i] = Vec3::Constant(-delta);
            boundary[i] = delta * this->values_[i];
        }
    }
    bool fixesValue() const override { return true; }
};

}  // namespace numels::fields
