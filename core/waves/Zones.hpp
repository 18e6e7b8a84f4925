#pragma once
// The zones of a case (case.json "zones", family zone) summed per cell: the
// rate and target the momentum predictor relaxes the velocity towards, and
// the relaxation of alpha after its transport. Where zones meet, rates add
// and the target is their rate-weighted mean.
//   Zones zones(caseDict, mesh, store);       // after U, alpha, gravity, the wave are in the store
//   predictor.setRelaxation(zones.rate(), zones.target());
//   zones.update(t + dt, U);                  // each pass, before the predictor
//   zones.relaxAlpha(alpha, t + dt, dt);      // after alpha's transport
#include "Export.hpp"
#include "dictionary/Dict.hpp"
#include "fields/CellField.hpp"
#include "waves/Zone.hpp"

#include <memory>
#include <span>
#include <vector>

namespace numels::waves {

class NUMELS_API Zones {
public:
    /// The parameters a case's "zones" section is read with: an object of named zones.
    Zones(const Dict& zonesSection, const mesh::PolyMesh& mesh, const fields::FieldStore& store);

    /// Rates [1/s] and targets (mesh components) of the velocity at time t, from the latest U.
    void update(double t, std::span<const Vec3> U);
    std::span<const double> rate() const { return rate_; }
    std::span<const Vec3> target() const { return target_; }
    /// alpha relaxed over the step dt ending at t: alpha* + (alpha - alpha*) e^{-r dt}.
    void relaxAlpha(fields::CellField<double>& alpha, double t, double dt);

private:
    const mesh::PolyMesh& mesh_;
    std::vector<std::unique_ptr<Zone>> zones_;
    std::vector<double> rate_, alphaRate_, alphaTarget_;
    std::vector<Vec3> target_;
};

}  // namespace numels::waves
