#pragma once
// The shared part of the alpha conditions that let water in by a face's wet
// fraction (stillWaterAlpha, waveAlpha): where the flux enters, the face
// value is inflow_[i], set by the condition's update(); where it leaves,
// zero gradient.
#include "fields/PatchField.hpp"
#include "mesh/Patch.hpp"

#include <vector>

namespace numels::boundary {

class InflowAlpha : public fields::PatchField<double> {
public:
    explicit InflowAlpha(const fields::PatchContext& context);
    void evaluate(std::span<const double> cellValues) override;
    void valueCoeffs(std::span<double> internal, std::span<double> boundary) const override;
    void gradientCoeffs(std::span<double> internal, std::span<double> boundary) const override;

protected:
    bool inflow(Index i) const { return (*flux_)[patch().start + i] < 0.0; }
    const std::vector<double>* flux_;
    std::vector<double> inflow_;  ///< each face's alpha where the flux enters
};

}  // namespace numels::boundary
