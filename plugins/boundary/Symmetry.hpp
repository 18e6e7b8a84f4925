#pragma once
// symmetry: a mirror plane. Scalars have zero normal gradient; vectors lose
// their normal component on the face: u_f = u_P - (u_P . n) n. On a mesh
// that moves, the normal component is the grid's there (no flux through
// the plane relative to it): a half domain's centre plane that the hull's
// surge, heave and pitch keep in place, a slip wall moving with the mesh.
#include "fields/PatchField.hpp"

namespace numels::boundary {

template <class T> class Symmetry : public fields::PatchField<T> {
public:
    Symmetry(const fields::PatchContext& context, const Dict& dict);
    static ParamSpec parameters() { return {}; }
    void evaluate(std::span<const T> cellValues) override;
    void valueCoeffs(std::span<T> internal, std::span<T> boundary) const override;
    void gradientCoeffs(std::span<T> internal, std::span<T> boundary) const override;

protected:
    Vec3 normal(Index i) const;
    std::vector<T> cellValues_;  ///< adjacent cell values at the last evaluate(), for the explicit part
    const fields::FieldStore& store_;  ///< the mesh's placement
};

}  // namespace numels::boundary
