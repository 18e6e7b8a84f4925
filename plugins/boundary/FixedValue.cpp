#include "FixedValue.hpp"

#include "fields/FieldStore.hpp"
#include "mesh/PolyMesh.hpp"
#include "motion/MeshPlacement.hpp"
#include "registry/Registrar.hpp"

namespace numels::boundary {

template <class T>
FixedValue<T>::FixedValue(const fields::PatchContext& context, const Dict& dict)
    : FixedValue(context, fields::readValue<T>(dict, "value")) {}

template <class T>
FixedValue<T>::FixedValue(const fields::PatchContext& context, const T& value)
    : fields::PatchField<T>(context), value_(value) {
    std::fill(this->values_.begin(), this->values_.end(), value_);
}

template <class T> ParamSpec FixedValue<T>::parameters() {
    ParamSpec spec;
    spec.required("value", fields::valueParamType<T>(), "", "the value on the patch");
    return spec;
}

template <class T> void FixedValue<T>::update(double) { evaluate({}); }

template <class T> void FixedValue<T>::evaluate(std::span<const T>) {
    T value = value_;
    if constexpr (std::is_same_v<T, Vec3>) value = this->fields_.placement().toMeshVector(value_);
    std::fill(this->values_.begin(), this->values_.end(), value);
}

template <class T> void FixedValue<T>::valueCoeffs(std::span<T> internal, std::span<T> boundary) const {
    for (Index i = 0; i < this->size(); ++i) {
        internal[i] = zeroValue<T>();
        boundary[i] = this->values_[i];
    }
}

template <class T> void FixedValue<T>::gradientCoeffs(std::span<T> internal, std::span<T> boundary) const {
    for (Index i = 0; i < this->size(); ++i) {
        const double delta = this->deltaCoeff(i);
        if constexpr (std::is_same_v<T, double>)
            internal[i] = -delta;
        else
            internal[i] = Vec3::Constant(-delta);
        boundary[i] = delta * this->values_[i];
    }
}

template class FixedValue<double>;
template class FixedValue<Vec3>;

namespace {
const registry::Registrar<fields::PatchField<double>, FixedValue<double>> registerScalar{
    "fixedValue", "a given value on the patch", FixedValue<double>::parameters()};
const registry::Registrar<fields::PatchField<Vec3>, FixedValue<Vec3>> registerVector{
    "fixedValue", "a given value on the patch", FixedValue<Vec3>::parameters()};
}  // namespace

}  // namespace numels::boundary
