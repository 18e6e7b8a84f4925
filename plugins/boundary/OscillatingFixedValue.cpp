#include "OscillatingFixedValue.hpp"

#include "registry/Registrar.hpp"

#include <cmath>
#include <numbers>

namespace numels::boundary {

template <class T>
OscillatingFixedValue<T>::OscillatingFixedValue(const fields::PatchContext& context, const Dict& dict)
    : FixedValue<T>(context, fields::readValue<T>(dict, "mean")), mean_(fields::readValue<T>(dict, "mean")),
      amplitude_(fields::readValue<T>(dict, "amplitude")), period_(dict.get<double>("period")),
      phase_(dict.get<double>("phase") * std::numbers::pi / 180.0) {
    if (!(period_ > 0)) dict.fail("expected a positive period", "period");
    update(0.0);
}

template <class T> ParamSpec OscillatingFixedValue<T>::parameters() {
    ParamSpec spec;
    spec.required("mean", fields::valueParamType<T>(), "", "the mean value")
        .required("amplitude", fields::valueParamType<T>(), "", "the amplitude of the sine")
        .required("period", ParamType::number, "s", "the period of the sine")
        .optional("phase", ParamType::number, 0.0, "deg", "the phase at t = 0");
    return spec;
}

template <class T> void OscillatingFixedValue<T>::update(double time) {
    this->value_ = mean_ + std::sin(2.0 * std::numbers::pi * time / period_ + phase_) * amplitude_;
    std::fill(this->values_.begin(), this->values_.end(), this->value_);
}

template class OscillatingFixedValue<double>;
template class OscillatingFixedValue<Vec3>;

namespace {
const char* summary = "a value mean + amplitude sin(2 pi t / period + phase) on the patch";
const registry::Registrar<fields::PatchField<double>, OscillatingFixedValue<double>> registerScalar{
    "oscillatingFixedValue", summary, OscillatingFixedValue<double>::parameters()};
const registry::Registrar<fields::PatchField<Vec3>, OscillatingFixedValue<Vec3>> registerVector{
    "oscillatingFixedValue", summary, OscillatingFixedValue<Vec3>::parameters()};
}  // namespace

}  // namespace numels::boundary
