#include "fields/CellField.hpp"

#include "InputError.hpp"
#include "mesh/PolyMesh.hpp"

#include <stdexcept>

namespace numels::fields {

template <class T>
CellField<T>::CellField(std::string name, const mesh::PolyMesh& mesh, const T& initial)
    : name_(std::move(name)), mesh_(mesh), values_(mesh.nCells(), initial), boundary_(mesh.patches().size()) {}

template <class T> void CellField<T>::setBoundary(Index patch, std::unique_ptr<PatchField<T>> condition) {
    boundary_[patch] = std::move(condition);
}

template <class T> void CellField<T>::updateBoundary(double time) {
    for (auto& b : boundary_)
        if (b) b->update(time);
    correctBoundary();
}

template <class T> void CellField<T>::correctBoundary() {
    for (std::size_t p = 0; p < boundary_.size(); ++p) {
        if (!boundary_[p])
            throw InputError("field " + name_ + " has no condition on patch \"" + mesh_.patches()[p].name + "\"");
        boundary_[p]->evaluate(values_);
    }
}

template <class T> void CellField<T>::correctBoundaryWithGradient(std::span<const GradientOf<T>> grad) {
    if (grad.size() < values_.size())
        throw std::invalid_argument("field " + name_ + ": fewer cell gradients than cells");
    for (std::size_t p = 0; p < boundary_.size(); ++p) {
        if (!boundary_[p])
            throw InputError("field " + name_ + " has no condition on patch \"" + mesh_.patches()[p].name + "\"");
        boundary_[p]->evaluateWithGradient(values_, grad);
    }
}

template <class T> T CellField<T>::boundaryFaceValue(Index f) const {
    const Index p = mesh_.patchOfFace(f);
    return boundary_[p]->values()[f - mesh_.patches()[p].start];
}

template class CellField<double>;
template class CellField<Vec3>;

}  // namespace numels::fields
