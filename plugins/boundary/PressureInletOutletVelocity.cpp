#include "PressureInletOutletVelocity.hpp"

#include "fields/FieldStore.hpp"
#include "mesh/PolyMesh.hpp"
#include "registry/Registrar.hpp"

namespace numels::boundary {

PressureInletOutletVelocity::PressureInletOutletVelocity(const fields::PatchContext& context, const Dict& dict)
    : fields::PatchField<Vec3>(context), tangential_(dict.get<Vec3>("tangentialVelocity")),
      flux_(&context.fields.faceScalar(dict.get<std::string>("flux"))) {
    std::fill(values_.begin(), values_.end(), Vec3::Zero());
}

ParamSpec PressureInletOutletVelocity::parameters() {
    ParamSpec s;
    s.optional("tangentialVelocity", ParamType::vector, nlohmann::json::array({0, 0, 0}), "m/s",
               "the velocity along the patch where flow enters (its normal part is dropped)")
        .optional("flux", ParamType::string, "phi", "", "the face flux whose sign tells inflow from outflow");
    return s;
}

bool PressureInletOutletVelocity::inflow(Index i) const { return (*flux_)[patch().start + i] < 0.0; }

Vec3 PressureInletOutletVelocity::normal(Index i) const {
    const Index f = patch().start + i;
    return mesh_.geometry().Sf[f] / mesh_.geometry().magSf[f];
}

void PressureInletOutletVelocity::evaluate(std::span<const Vec3> cellValues) {
    for (Index i = 0; i < size(); ++i) {
        const Vec3& u = cellValues[faceCell(i)];
        if (!inflow(i)) {
            values_[i] = u;
            continue;
        }
        const Vec3 n = normal(i);
        values_[i] = u.dot(n) * n + (tangential_ - tangential_.dot(n) * n);
    }
}

// Component-wise coefficients cannot hold the projection n n^T: an inflow
// face is fixed at its last evaluated value (the solve is then explicit in
// the normal part), an outflow face is zero gradient.
void PressureInletOutletVelocity::valueCoeffs(std::span<Vec3> internal, std::span<Vec3> boundary) const {
    for (Index i = 0; i < size(); ++i) {
        const bool in = inflow(i);
        internal[i] = in ? Vec3::Zero() : Vec3::Ones();
        boundary[i] = in ? values_[i] : Vec3::Zero();
    }
}

void PressureInletOutletVelocity::gradientCoeffs(std::span<Vec3> internal, std::span<Vec3> boundary) const {
    for (Index i = 0; i < size(); ++i) {
        const double delta = inflow(i) ? deltaCoeff(i) : 0.0;
        internal[i] = Vec3::Constant(-delta);
        boundary[i] = delta * values_[i];
    }
}

namespace {
const registry::Registrar<fields::PatchField<Vec3>, PressureInletOutletVelocity> registerPiov{
    "pressureInletOutletVelocity", "zero gradient out; normal velocity from the cell where flow enters",
    PressureInletOutletVelocity::parameters()};
}

}  // namespace numels::boundary
