#include "InletOutlet.hpp"

#include "fields/FieldStore.hpp"
#include "mesh/PolyMesh.hpp"
#include "registry/Registrar.hpp"

namespace numels::boundary {

template <class T>
InletOutlet<T>::InletOutlet(const fields::PatchContext& context, const Dict& dict)
    : fields::PatchField<T>(context), inletValue_(fields::readValue<T>(dict, "inletValue")),
      fluxName_(dict.get<std::string>("flux")),
      flux_(&this->fields_.faceScalar(fluxName_)) {  // an unknown name throws, listing the known ones
    std::fill(this->values_.begin(), this->values_.end(), inletValue_);
}

template <class T> ParamSpec InletOutlet<T>::parameters() {
    ParamSpec spec;
    spec.required("inletValue", fields::valueParamType<T>(), "", "the value where flow enters")
        .optional("flux", ParamType::string, "phi", "", "the face flux whose sign tells inflow from outflow");
    return spec;
}

template <class T> bool InletOutlet<T>::inflow(Index i) const {
    return (*flux_)[this->patch().start + i] < 0.0;  // the flux found once, not by name per face
}

template <class T> void InletOutlet<T>::evaluate(std::span<const T> cellValues) {
    for (Index i = 0; i < this->size(); ++i) this->values_[i] = inflow(i) ? inletValue_ : cellValues[this->faceCell(i)];
}

template <class T> void InletOutlet<T>::valueCoeffs(std::span<T> internal, std::span<T> boundary) const {
    for (Index i = 0; i < this->size(); ++i) {
        const bool in = inflow(i);
        if constexpr (std::is_same_v<T, double>)
            internal[i] = in ? 0.0 : 1.0;
        else
            internal[i] = in ? Vec3::Zero() : Vec3::Ones();
        boundary[i] = in ? inletValue_ : zeroValue<T>();
    }
}

template <class T> void InletOutlet<T>::gradientCoeffs(std::span<T> internal, std::span<T> boundary) const {
    for (Index i = 0; i < this->size(); ++i) {
        const double delta = inflow(i) ? this->deltaCoeff(i) : 0.0;
        if constexpr (std::is_same_v<T, double>)
            internal[i] = -delta;
        else
            internal[i] = Vec3::Constant(-delta);
        boundary[i] = delta * inletValue_;
    }
}

template class InletOutlet<double>;
template class InletOutlet<Vec3>;

namespace {
const registry::Registrar<fields::PatchField<double>, InletOutlet<double>> registerScalar{
    "inletOutlet", "fixed value on inflow, zero gradient on outflow", InletOutlet<double>::parameters()};
const registry::Registrar<fields::PatchField<Vec3>, InletOutlet<Vec3>> registerVector{
    "inletOutlet", "fixed value on inflow, zero gradient on outflow", InletOutlet<Vec3>::parameters()};
}  // namespace

}  // namespace numels::boundary
