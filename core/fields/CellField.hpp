#pragma once
// A cell-centred field: one value per cell and one PatchField per patch.
// Values are a plain array (structure of arrays); the boundary conditions
// are made by the `boundary` registry from boundary.<patch>.<field>.
#include "Export.hpp"
#include "Types.hpp"
#include "fields/PatchField.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::fields {

template <class T> class NUMELS_API CellField {
public:
    CellField(std::string name, const mesh::PolyMesh& mesh, const T& initial);

    const std::string& name() const { return name_; }
    const mesh::PolyMesh& mesh() const { return mesh_; }
    Index size() const { return static_cast<Index>(values_.size()); }
    T& operator[](Index c) { return values_[c]; }
    const T& operator[](Index c) const { return values_[c]; }
    std::span<T> values() { return values_; }
    std::span<const T> values() const { return values_; }
    std::vector<T>& data() { return values_; }

    void setBoundary(Index patch, std::unique_ptr<PatchField<T>> condition);
    bool hasBoundary(Index patch) const { return boundary_[patch] != nullptr; }
    const PatchField<T>& boundary(Index patch) const { return *boundary_[patch]; }
    PatchField<T>& boundary(Index patch) { return *boundary_[patch]; }

    /// Update time-dependent conditions, then evaluate every face value.
    void updateBoundary(double time);
    /// Evaluate every patch's face values from the cell values.
    void correctBoundary();
    /// As correctBoundary(), with the cell gradients (grad: nCells values, e.g.
    /// the last one the gradient scheme gave): zeroGradient faces then take
    /// phi_P + grad_P . t (t the face centre's offset from the cell centre
    /// tangential to the face), second order on non-orthogonal wall cells.
    /// Solvers call it where schemes.nonOrthogonalCorrection is not "none".
    void correctBoundaryWithGradient(std::span<const GradientOf<T>> grad);
    /// The value on boundary face f (global face index).
    T boundaryFaceValue(Index f) const;

private:
    std::string name_;
    const mesh::PolyMesh& mesh_;
    std::vector<T> values_;
    std::vector<std::unique_ptr<PatchField<T>>> boundary_;
};

}  // namespace numels::fields

extern template class numels::fields::CellField<double>;
extern template class numels::fields::CellField<numels::Vec3>;
