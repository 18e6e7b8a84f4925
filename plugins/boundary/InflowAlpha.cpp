#include "InflowAlpha.hpp"

#include "fields/FieldStore.hpp"

namespace numels::boundary {

InflowAlpha::InflowAlpha(const fields::PatchContext& context)
    : fields::PatchField<double>(context), flux_(&context.fields.faceScalar("phi")), inflow_(values_.size(), 0.0) {}

void InflowAlpha::evaluate(std::span<const double> cellValues) {
    for (Index i = 0; i < size(); ++i) values_[i] = inflow(i) ? inflow_[i] : cellValues[faceCell(i)];
}

void InflowAlpha::valueCoeffs(std::span<double> internal, std::span<double> boundary) const {
    for (Index i = 0; i < size(); ++i) {
        const bool in = inflow(i);
        internal[i] = in ? 0.0 : 1.0;
        boundary[i] = in ? inflow_[i] : 0.0;
    }
}

void InflowAlpha::gradientCoeffs(std::span<double> internal, std::span<double> boundary) const {
    for (Index i = 0; i < size(); ++i) {
        const double delta = inflow(i) ? deltaCoeff(i) : 0.0;
        internal[i] = -delta;
        boundary[i] = delta * inflow_[i];
    }
}

}  // namespace numels::boundary
