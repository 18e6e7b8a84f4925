#pragma once
// Solver mode "alphaTransport": the volume fraction carried by a prescribed
// velocity field (REFERENCE.md eq. 1 on a fixed grid), a composition of the
// prescribed face flux and the AlphaEquation. In TimeLoop's stages:
//   beginStep  alpha's explicit half with the flux and boundary values of t^n;
//              boundaries to t + dt
//   flowPass   the prescribed flux at t + dt (the "flow" is given)
//   transport  the AlphaEquation with the new flux
//   finishStep non-finite check, volume and bounds
//   "physics": {"model": "alphaTransport", "velocity": {"type": "singleVortex", "period": 2}},
//   "schemes": {"time": "CrankNicolson", "convection": {"alpha": "CICSAM"}},
//   "solvers": {"alpha": {"tolerance": 1e-8, "maxIterations": 20}}
#include "Export.hpp"
#include "algorithm/AlphaEquation.hpp"
#include "algorithm/SolverMode.hpp"
#include "fields/VelocityField.hpp"

#include <memory>
#include <vector>

namespace numels::algorithm {

class NUMELS_API AlphaTransport : public SolverMode {
public:
    AlphaTransport(const SolverModeContext& context, const Dict& physics);

    std::vector<std::string> writableFields() const override { return {"alpha", "U"}; }
    std::vector<io::CellArray> fieldArrays(const std::vector<std::string>& names) override;
    double courant(double deltaT) override;
    OuterCorrectors outerCorrectors() const override { return OuterCorrectors(1); }
    void beginStep(double t, double deltaT) override;
    double flowPass(int pass) override;
    void transport(double t, double deltaT) override;
    void finishStep(double deltaT) override;
    void stateRestored(double t) override;
    std::string historyName() const override { return "alpha"; }
    std::vector<std::string> historyColumns() const override;
    std::vector<double> historyRow() const override;
    std::string progress() const override;
    std::string summary() const override;
    std::vector<StageTime> stageTimes() const override;

    const fields::CellField<double>& alpha() const { return alpha_; }
    const std::vector<double>& initialAlpha() const { return alpha0_; }
    const time::TimeControl& time() const { return time_; }
    int lastIterations() const { return equation_->iterations(); }
    double lastResidual() const { return equation_->residual(); }

    static ParamSpec physicsParameters();
    static ParamSpec schemesParameters();
    static ParamSpec solverParameters();

private:
    const mesh::PolyMesh& mesh_;
    const time::TimeControl& time_;
    std::unique_ptr<fields::VelocityField> velocity_;
    std::string schemeName_;
    fields::CellField<double> alpha_;
    std::vector<double> alpha0_;
    std::vector<double> flux_;  ///< face flux of the prescribed velocity, "phi" for the boundary conditions
    std::unique_ptr<AlphaEquation> equation_;
    std::vector<double> work_;
    fields::CellField<Vec3> U_;  ///< the prescribed velocity at the cell centres, for output and sampling
    /// U_ at time t.
    void updateVelocityField(double t);
    double volume_ = 0, minAlpha_ = 0, maxAlpha_ = 0;
    double fluxSeconds_ = 0;
};

}  // namespace numels::algorithm
