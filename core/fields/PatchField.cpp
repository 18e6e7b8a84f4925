#include "fields/PatchField.hpp"

#include "mesh/NormalDistance.hpp"
#include "mesh/PolyMesh.hpp"
#include "registry/RegistryImpl.hpp"

namespace numels::fields {

template <class T>
PatchField<T>::PatchField(const PatchContext& context)
    : mesh_(context.mesh), patchIndex_(context.patch), fieldName_(context.fieldName), fields_(context.fields),
      values_(context.mesh.patches()[context.patch].size, zeroValue<T>()) {}

template <class T> const mesh::Patch& PatchField<T>::patch() const { return mesh_.patches()[patchIndex_]; }

template <class T> Index PatchField<T>::faceCell(Index i) const { return mesh_.owner()[patch().start + i]; }

template <class T> double PatchField<T>::deltaCoeff(Index i) const {
    const Index f = patch().start + i;
    const auto& g = mesh_.geometry();
    return 1.0 / mesh::flooredNormalDistance(g.Sf[f], g.magSf[f], g.d[f]);
}

template <> double readValue<double>(const Dict& dict, const std::string& key) { return dict.get<double>(key); }
template <> Vec3 readValue<Vec3>(const Dict& dict, const std::string& key) { return dict.get<Vec3>(key); }

template class PatchField<double>;
template class PatchField<Vec3>;

}  // namespace numels::fields

template class numels::registry::Registry<numels::fields::PatchField<double>>;
template class numels::registry::Registry<numels::fields::PatchField<numels::Vec3>>;

namespace {
// Created at load time so that `numels list` shows the family even when empty.
[[maybe_unused]] const auto& announcedScalar = numels::registry::Registry<numels::fields::PatchField<double>>::instance();
[[maybe_unused]] const auto& announcedVector = numels::registry::Registry<numels::fields::PatchField<numels::Vec3>>::instance();
}  // namespace
