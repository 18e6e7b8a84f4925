#pragma once
// zeroGradient: zero normal gradient (Neumann, zero flux). The face value is
// the adjacent cell value; given the cell gradient (evaluateWithGradient,
// CellField::correctBoundaryWithGradient) it is
//     phi_f = phi_P + grad(phi)_P . t,   t = d - (d . n) n,   d = C_f - C_P,
// the cell value carried along the face to its centre: only the offset
// tangential to the face, so the normal gradient stays zero. On a cell whose
// centre is not straight behind the face centre (a non-orthogonal wall cell)
// phi_P alone is off by grad(phi) . t, O(h), and the wall cell's Gauss
// gradient by O(1); with t the face value is second order.
//   "outlet": {"alpha": "zeroGradient"}
#include "fields/PatchField.hpp"

#include <vector>

namespace numels::boundary {

template <class T> class ZeroGradient : public fields::PatchField<T> {
public:
    ZeroGradient(const fields::PatchContext& context, const Dict& dict);
    static ParamSpec parameters() { return {}; }
    void evaluate(std::span<const T> cellValues) override;
    void evaluateWithGradient(std::span<const T> cellValues,
                              std::span<const fields::GradientOf<T>> cellGradients) override;
    void valueCoeffs(std::span<T> internal, std::span<T> boundary) const override;
    void gradientCoeffs(std::span<T> internal, std::span<T> boundary) const override;

private:
    std::vector<Vec3> tangentialOffset_;  ///< t per face (body-frame geometry: computed once)
    std::vector<T> correction_;           ///< grad_P . t of the last evaluation (zero after evaluate())
};

}  // namespace numels::boundary
