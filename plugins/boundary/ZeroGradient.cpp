#include "ZeroGradient.hpp"

#include "mesh/PolyMesh.hpp"
#include "registry/Registrar.hpp"

namespace numels::boundary {

template <class T>
ZeroGradient<T>::ZeroGradient(const fields::PatchContext& context, const Dict&)
    : fields::PatchField<T>(context), tangentialOffset_(this->size()), correction_(this->size(), zeroValue<T>()) {
    const auto& g = this->mesh().geometry();
    for (Index i = 0; i < this->size(); ++i) {
        const Index f = this->patch().start + i;
        const Vec3 n = g.Sf[f] / g.magSf[f];
        tangentialOffset_[i] = g.d[f] - g.d[f].dot(n) * n;
    }
}

template <class T> void ZeroGradient<T>::evaluate(std::span<const T> cellValues) {
    for (Index i = 0; i < this->size(); ++i) {
        correction_[i] = zeroValue<T>();
        this->values_[i] = cellValues[this->faceCell(i)];
    }
}

template <class T>
void ZeroGradient<T>::evaluateWithGradient(std::span<const T> cellValues,
                                           std::span<const fields::GradientOf<T>> cellGradients) {
    for (Index i = 0; i < this->size(); ++i) {
        const Index c = this->faceCell(i);
        if constexpr (std::is_same_v<T, double>)
            correction_[i] = cellGradients[c].dot(tangentialOffset_[i]);
        else
            correction_[i] = cellGradients[c].transpose() * tangentialOffset_[i];
        this->values_[i] = cellValues[c] + correction_[i];
    }
}

// phi_f = 1 phi_P + correction: the face value the condition last gave.
template <class T> void ZeroGradient<T>::valueCoeffs(std::span<T> internal, std::span<T> boundary) const {
    for (Index i = 0; i < this->size(); ++i) {
        if constexpr (std::is_same_v<T, double>)
            internal[i] = 1.0;
        else
            internal[i] = Vec3::Ones();
        boundary[i] = correction_[i];
    }
}

template <class T> void ZeroGradient<T>::gradientCoeffs(std::span<T> internal, std::span<T> boundary) const {
    for (Index i = 0; i < this->size(); ++i) {
        internal[i] = zeroValue<T>();
        boundary[i] = zeroValue<T>();
    }
}

template class ZeroGradient<double>;
template class ZeroGradient<Vec3>;

namespace {
const registry::Registrar<fields::PatchField<double>, ZeroGradient<double>> registerScalar{
    "zeroGradient", "zero normal gradient: face value from the cell value (and its tangential gradient)",
    ZeroGradient<double>::parameters()};
const registry::Registrar<fields::PatchField<Vec3>, ZeroGradient<Vec3>> registerVector{
    "zeroGradient", "zero normal gradient: face value from the cell value (and its tangential gradient)",
    ZeroGradient<Vec3>::parameters()};
}  // namespace

}  // namespace numels::boundary
