#include "Symmetry.hpp"

#include "fields/FieldStore.hpp"
#include "motion/MeshPlacement.hpp"

#include "mesh/PolyMesh.hpp"
#include "registry/Registrar.hpp"

namespace numels::boundary {

template <class T>
Symmetry<T>::Symmetry(const fields::PatchContext& context, const Dict&)
    : fields::PatchField<T>(context), cellValues_(this->size(), zeroValue<T>()), store_(context.fields) {}

template <class T> Vec3 Symmetry<T>::normal(Index i) const {
    const Index f = this->patch().start + i;
    return this->mesh().geometry().Sf[f] / this->mesh().geometry().magSf[f];
}

template <class T> void Symmetry<T>::evaluate(std::span<const T> cellValues) {
    for (Index i = 0; i < this->size(); ++i) {
        const T& vP = cellValues[this->faceCell(i)];
        cellValues_[i] = vP;
        if constexpr (std::is_same_v<T, double>) {
            this->values_[i] = vP;
        } else {
            // On a moving mesh the plane carries the fluid's normal velocity
            // along: u.n = u_grid.n, no flux relative to the grid.
            const Vec3 n = normal(i);
            const auto& placement = store_.placement();
            const double along =
                placement.moving ? placement.gridVelocity(this->mesh().geometry().Cf[this->patch().start + i]).dot(n)
                                 : 0.0;
            this->values_[i] = vP - (vP.dot(n) - along) * n;
        }
    }
}

template <class T> void Symmetry<T>::valueCoeffs(std::span<T> internal, std::span<T> boundary) const {
    for (Index i = 0; i < this->size(); ++i) {
        if constexpr (std::is_same_v<T, double>) {
            internal[i] = 1.0;
            boundary[i] = 0.0;
        } else {
            // Diagonal of (I - n n) implicit, the off-diagonal part explicit.
            const Vec3 n = normal(i);
            internal[i] = Vec3::Ones() - n.cwiseProduct(n);
            boundary[i] = this->values_[i] - internal[i].cwiseProduct(cellValues_[i]);
        }
    }
}

template <class T> void Symmetry<T>::gradientCoeffs(std::span<T> internal, std::span<T> boundary) const {
    for (Index i = 0; i < this->size(); ++i) {
        if constexpr (std::is_same_v<T, double>) {
            internal[i] = 0.0;
            boundary[i] = 0.0;
        } else {
            const double delta = this->deltaCoeff(i);
            const Vec3 n = normal(i);
            internal[i] = -delta * n.cwiseProduct(n);
            boundary[i] = delta * (this->values_[i] - cellValues_[i]) - internal[i].cwiseProduct(cellValues_[i]);
        }
    }
}

template class Symmetry<double>;
template class Symmetry<Vec3>;

namespace {
const registry::Registrar<fields::PatchField<double>, Symmetry<double>> registerScalar{
    "symmetry", "mirror plane: zero normal gradient", Symmetry<double>::parameters()};
const registry::Registrar<fields::PatchField<Vec3>, Symmetry<Vec3>> registerVector{
    "symmetry", "mirror plane: no normal component", Symmetry<Vec3>::parameters()};
}  // namespace

}  // namespace numels::boundary
