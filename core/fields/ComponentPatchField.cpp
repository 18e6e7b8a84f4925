#include "fields/ComponentPatchField.hpp"

#include "fields/CellField.hpp"
#include "mesh/PolyMesh.hpp"

namespace numels::fields {

namespace {
// Component k of the vector condition's coefficients. The vector scratch is
// per thread (and sized once), so const calls from several threads share
// nothing mutable.
void copyComponent(const PatchField<Vec3>& vector,
                   void (PatchField<Vec3>::*coeffs)(std::span<Vec3>, std::span<Vec3>) const, int k,
                   std::span<double> internal, std::span<double> boundary) {
    thread_local std::vector<Vec3> vi, vb;
    vi.resize(static_cast<std::size_t>(vector.size()));
    vb.resize(static_cast<std::size_t>(vector.size()));
    (vector.*coeffs)(vi, vb);
    for (std::size_t i = 0; i < vi.size(); ++i) {
        internal[i] = vi[i][k];
        boundary[i] = vb[i][k];
    }
}
}  // namespace

ComponentPatchField::ComponentPatchField(const PatchContext& context, const PatchField<Vec3>& vector, int component)
    : PatchField<double>(context), vector_(vector), component_(component) {}

void ComponentPatchField::evaluate(std::span<const double>) {
    const auto v = vector_.values();
    for (Index i = 0; i < size(); ++i) values_[i] = v[i][component_];
}

void ComponentPatchField::valueCoeffs(std::span<double> internal, std::span<double> boundary) const {
    copyComponent(vector_, &PatchField<Vec3>::valueCoeffs, component_, internal, boundary);
}

void ComponentPatchField::gradientCoeffs(std::span<double> internal, std::span<double> boundary) const {
    copyComponent(vector_, &PatchField<Vec3>::gradientCoeffs, component_, internal, boundary);
}

void attachComponentBoundary(CellField<double>& scalar, const CellField<Vec3>& vector, int component,
                             const FieldStore& store) {
    const auto& mesh = scalar.mesh();
    for (Index p = 0; p < static_cast<Index>(mesh.patches().size()); ++p)
        scalar.setBoundary(p, std::make_unique<ComponentPatchField>(PatchContext{mesh, p, scalar.name(), store},
                                                                    vector.boundary(p), component));
}

}  // namespace numels::fields
