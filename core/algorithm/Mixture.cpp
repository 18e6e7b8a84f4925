#include "algorithm/Mixture.hpp"

#include "fields/CalculatedPatchField.hpp"
#include "fields/FieldStore.hpp"
#include "mesh/PolyMesh.hpp"

#include <algorithm>

namespace numels::algorithm {

namespace {

Phase readPhase(const Dict& physics, const std::string& key, const std::string& defaultName) {
    ParamSpec spec;
    spec.optional("name", ParamType::string, defaultName, "", "a name for the log")
        .required("rho", ParamType::number, "kg/m3", "density")
        .required("nu", ParamType::number, "m2/s", "kinematic viscosity");
    const Dict d = physics.sub(key).validated(spec, "physics." + key);
    Phase p{d.get<std::string>("name"), d.get<double>("rho"), d.get<double>("nu")};
    if (!(p.rho > 0)) d.fail("expected a positive density", "rho");
    if (!(p.nu >= 0)) d.fail("expected a non-negative viscosity", "nu");
    return p;
}

double clip(double alpha) { return std::clamp(alpha, 0.0, 1.0); }

}  // namespace

void Mixture::declare(ParamSpec& spec) {
    spec.required("phase1", ParamType::object, "", "the phase alpha measures (water): {\"name\", \"rho\", \"nu\"}")
        .required("phase2", ParamType::object, "", "the other phase (air): {\"name\", \"rho\", \"nu\"}")
        .choice("viscosity", {"mu", "nu"}, "mu",
                "what is mixed linearly in alpha: dynamic viscosity (interFoam) or kinematic (the paper)");
}

Mixture::Mixture(const Dict& physics)
    : phase1_(readPhase(physics, "phase1", "water")), phase2_(readPhase(physics, "phase2", "air")),
      mixNu_(physics.get<std::string>("viscosity") == "nu") {}

double Mixture::rho(double alpha) const {
    const double a = clip(alpha);
    return a * phase1_.rho + (1.0 - a) * phase2_.rho;
}

double Mixture::mu(double alpha) const {
    const double a = clip(alpha);
    if (mixNu_) return rho(a) * (a * phase1_.nu + (1.0 - a) * phase2_.nu);
    return a * phase1_.rho * phase1_.nu + (1.0 - a) * phase2_.rho * phase2_.nu;
}

void Mixture::update(const fields::CellField<double>& alpha, fields::CellField<double>& rho,
                     fields::CellField<double>& mu) const {
    const auto& mesh = alpha.mesh();
    for (Index c = 0; c < mesh.nCells(); ++c) {
        rho[c] = this->rho(alpha[c]);
        mu[c] = this->mu(alpha[c]);
    }
    for (Index p = 0; p < static_cast<Index>(mesh.patches().size()); ++p) {
        auto rhoFaces = dynamic_cast<fields::CalculatedPatchField<double>&>(rho.boundary(p)).faceValues();
        auto muFaces = dynamic_cast<fields::CalculatedPatchField<double>&>(mu.boundary(p)).faceValues();
        const Index start = mesh.patches()[p].start;
        for (Index i = 0; i < static_cast<Index>(rhoFaces.size()); ++i) {
            const double a = alpha.boundaryFaceValue(start + i);
            rhoFaces[i] = this->rho(a);
            muFaces[i] = this->mu(a);
        }
    }
}

void makeCalculatedBoundary(fields::CellField<double>& field, const fields::FieldStore& store) {
    const auto& mesh = field.mesh();
    for (Index p = 0; p < static_cast<Index>(mesh.patches().size()); ++p)
        field.setBoundary(p, std::make_unique<fields::CalculatedPatchField<double>>(
                                 fields::PatchContext{mesh, p, field.name(), store}));
}

}  // namespace numels::algorithm
