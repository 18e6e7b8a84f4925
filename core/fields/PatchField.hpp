#pragma once
// Plugin family `boundary`: the condition of one field on one patch
// ("boundary": {"inlet": {"alpha": {"type": "fixedValue", "value": 1}}}).
// A PatchField owns its face values and gives the coefficients the
// discretisation needs, per face:
//     face value       phi_f   = valueInternal * phi_P + valueBoundary
//     normal gradient  snGrad  = gradInternal  * phi_P + gradBoundary
// (component-wise for vectors). Conditions are templates over the value type
// and register once for scalars and once for vectors (familyVariant).
// evaluateWithGradient() lets a condition that extrapolates the cell value
// (zeroGradient) use the cell gradient for a second-order face value on
// non-orthogonal cells; the others ignore the gradient (CellField::
// correctBoundaryWithGradient).
#include "Export.hpp"
#include "Types.hpp"
#include "dictionary/Dict.hpp"
#include "registry/Registry.hpp"

#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace numels::mesh {
class PolyMesh;
struct Patch;
}  // namespace numels::mesh

namespace numels::fields {

class FieldStore;

/// The cell gradient of a field value: grad(phi) for a scalar; for a vector u,
/// the matrix G with G(i, j) = d u_j / d x_i (OpenFOAM's grad(U)), so that
/// the change of u along t is G^T t.
template <class T> using GradientOf = std::conditional_t<std::is_same_v<T, double>, Vec3, Mat3>;

struct PatchContext {
    const mesh::PolyMesh& mesh;
    Index patch;            ///< index of the patch in mesh.patches()
    std::string fieldName;  ///< e.g. "alpha", "U"
    const FieldStore& fields;
};

template <class T> class NUMELS_API PatchField {
public:
    using Context = PatchContext;
    static constexpr std::string_view family = "boundary";
    static constexpr std::string_view familyVariant = std::is_same_v<T, double> ? "scalar" : "vector";
    static constexpr std::string_view familyDescription = "boundary conditions per patch and field (boundary.<patch>.<field>)";

    explicit PatchField(const PatchContext& context);
    virtual ~PatchField() = default;

    /// Refresh time-dependent data (t is the time the values are for).
    virtual void update(double /*time*/) {}
    /// Set the face values from the adjacent cell values.
    virtual void evaluate(std::span<const T> cellValues) = 0;
    /// As evaluate(), given the cell gradients too (nCells each); by default the gradient is not used.
    virtual void evaluateWithGradient(std::span<const T> cellValues, std::span<const GradientOf<T>> /*cellGradients*/) {
        evaluate(cellValues);
    }
    /// Coefficients of the face value (see above), one per face of the patch.
    virtual void valueCoeffs(std::span<T> internal, std::span<T> boundary) const = 0;
    /// Coefficients of the face-normal gradient.
    virtual void gradientCoeffs(std::span<T> internal, std::span<T> boundary) const = 0;
    /// True where the condition fixes the value (a Dirichlet condition).
    virtual bool fixesValue() const { return false; }

    std::span<const T> values() const { return values_; }
    const mesh::Patch& patch() const;
    const mesh::PolyMesh& mesh() const { return mesh_; }
    Index size() const { return static_cast<Index>(values_.size()); }

protected:
    /// Owner cell of face i of the patch.
    Index faceCell(Index i) const;
    /// 1 / (n . d) for face i, d = C_f - C_P: the coefficient of a normal
    /// gradient, with n . d floored at 0.05 |d| as on internal faces (NormalDistance).
    double deltaCoeff(Index i) const;

    const mesh::PolyMesh& mesh_;
    Index patchIndex_;
    std::string fieldName_;
    const FieldStore& fields_;
    std::vector<T> values_;
};

/// Read a value of the field's type ("value": 1 or "value": [1, 0, 0]).
template <class T> T readValue(const Dict& dict, const std::string& key);
template <> NUMELS_API double readValue<double>(const Dict& dict, const std::string& key);
template <> NUMELS_API Vec3 readValue<Vec3>(const Dict& dict, const std::string& key);
/// The ParamSpec type of a field value: number or 3-vector.
template <class T> constexpr ParamType valueParamType() {
    return std::is_same_v<T, double> ? ParamType::number : ParamType::vector;
}

}  // namespace numels::fields

extern template class numels::fields::PatchField<double>;
extern template class numels::fields::PatchField<numels::Vec3>;
extern template class numels::registry::Registry<numels::fields::PatchField<double>>;
extern template class numels::registry::Registry<numels::fields::PatchField<numels::Vec3>>;
