#include "PrghPressure.hpp"

#include "fields/CellField.hpp"
#include "fields/FieldStore.hpp"
#include "mesh/PolyMesh.hpp"
#include "registry/Registrar.hpp"

namespace numels::boundary {

namespace {
const fields::FieldStore& requirePrgh(const fields::PatchContext& context, const Dict& dict, const char* type) {
    if (context.fieldName != "p_rgh")
        dict.fail(std::string(type) + " sets p_rgh from a pressure; it cannot serve \"" + context.fieldName +
                  "\" (use it for p_rgh of a twoPhase run)");
    return context.fields;
}
}  // namespace

PrghPressure::PrghPressure(const fields::PatchContext& context, const Dict& dict, Kind kind)
    : fields::PatchField<double>(context), kind_(kind),
      pressure_(dict.get<double>(kind == Kind::totalPressure ? "p0" : "p")),
      gravity_(requirePrgh(context, dict, kind == Kind::totalPressure ? "prghTotalPressure" : "prghPressure")
                   .gravity(kind == Kind::totalPressure ? "prghTotalPressure" : "prghPressure")),
      rho_(context.fields.scalar("rho")) {
    if (kind_ == Kind::totalPressure) {
        U_ = &context.fields.vector("U");
        flux_ = &context.fields.faceScalar("phi");
    }
    std::fill(values_.begin(), values_.end(), pressure_);
}

void PrghPressure::update(double) { evaluate({}); }

void PrghPressure::evaluate(std::span<const double>) {
    const auto& Cf = mesh_.geometry().Cf;
    for (Index i = 0; i < size(); ++i) {
        const Index f = patch().start + i;
        const double rho = rho_.boundaryFaceValue(f);
        double p = pressure_;
        if (kind_ == Kind::totalPressure && (*flux_)[f] < 0.0) p -= 0.5 * rho * U_->boundaryFaceValue(f).squaredNorm();
        values_[i] = p - rho * gravity_.gh(Cf[f]);
    }
}

void PrghPressure::valueCoeffs(std::span<double> internal, std::span<double> boundary) const {
    for (Index i = 0; i < size(); ++i) {
        internal[i] = 0.0;
        boundary[i] = values_[i];
    }
}

void PrghPressure::gradientCoeffs(std::span<double> internal, std::span<double> boundary) const {
    for (Index i = 0; i < size(); ++i) {
        const double delta = deltaCoeff(i);
        internal[i] = -delta;
        boundary[i] = delta * values_[i];
    }
}

ParamSpec PrghStaticPressure::parameters() {
    ParamSpec s;
    s.required("p", ParamType::number, "Pa", "the static pressure p on the patch");
    return s;
}

ParamSpec PrghTotalPressure::parameters() {
    ParamSpec s;
    s.required("p0", ParamType::number, "Pa", "the total pressure: p0 - 1/2 rho |U|^2 where flow enters, p0 where it leaves");
    return s;
}

namespace {
const registry::Registrar<fields::PatchField<double>, PrghStaticPressure> registerStatic{
    "prghPressure", "p_rgh from a fixed static pressure p (p - rho gh)", PrghStaticPressure::parameters()};
const registry::Registrar<fields::PatchField<double>, PrghTotalPressure> registerTotal{
    "prghTotalPressure", "p_rgh from a total pressure p0: an open atmosphere (air may enter)",
    PrghTotalPressure::parameters()};
}  // namespace

}  // namespace numels::boundary
