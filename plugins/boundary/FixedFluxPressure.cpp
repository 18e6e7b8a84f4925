#include "FixedFluxPressure.hpp"

#include "fields/FieldStore.hpp"
#include "mesh/PolyMesh.hpp"
#include "registry/Registrar.hpp"

namespace numels::boundary {

namespace {
const fields::FieldStore& requirePrgh(const fields::PatchContext& context, const Dict& dict) {
    if (context.fieldName != "p_rgh")
        dict.fail("fixedFluxPressure balances gravity on p_rgh; it cannot serve \"" + context.fieldName +
                         "\" (use zeroGradient)");
    return context.fields;
}
}  // namespace

FixedFluxPressure::FixedFluxPressure(const fields::PatchContext& context, const Dict& dict)
    : fields::PatchField<double>(context), bodyForce_(requirePrgh(context, dict).faceScalar("ghSnGradRho")) {}

double FixedFluxPressure::gradient(Index i) const {
    const Index f = patch().start + i;
    return -bodyForce_[f] / mesh_.geometry().magSf[f];
}

void FixedFluxPressure::evaluate(std::span<const double> cellValues) {
    for (Index i = 0; i < size(); ++i) values_[i] = cellValues[faceCell(i)] + gradient(i) / deltaCoeff(i);
}

void FixedFluxPressure::valueCoeffs(std::span<double> internal, std::span<double> boundary) const {
    for (Index i = 0; i < size(); ++i) {
        internal[i] = 1.0;
        boundary[i] = gradient(i) / deltaCoeff(i);
    }
}

void FixedFluxPressure::gradientCoeffs(std::span<double> internal, std::span<double> boundary) const {
    for (Index i = 0; i < size(); ++i) {
        internal[i] = 0.0;
        boundary[i] = gradient(i);
    }
}

namespace {
const registry::Registrar<fields::PatchField<double>, FixedFluxPressure> registerFixedFlux{
    "fixedFluxPressure", "p_rgh gradient that holds the face gravity: walls of a twoPhase run",
    FixedFluxPressure::parameters()};
}

}  // namespace numels::boundary
