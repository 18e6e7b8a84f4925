#pragma once
// The outer-corrector controller of a time step: how many times the stages
// inside the step (flow, and with moving bodies the mesh placement and the
// 6-DoF solve) are repeated, and when they have converged. OpenFOAM's PIMPLE
// nOuterCorrectors with outerCorrectorResidualControl, as one object that the
// driver asks after each pass:
//   "solvers": {"nOuterCorrectors": 4, "outerTolerance": 1e-6}
// runs at least one pass and at most four, and stops early once the step's
// measure (the mode's outer residual; later also pose and load changes)
// falls below 1e-6. outerTolerance 0 runs every pass (the default).
#include "Export.hpp"
#include "Types.hpp"

#include <span>
#include "dictionary/Dict.hpp"
#include "dictionary/ParamSpec.hpp"

namespace numels::mesh {
class PolyMesh;
}

namespace numels::algorithm {

/// The outer residual of a flow pass: max |U - U_before| / max |U| (0 at rest)
/// over the owned cells of every rank (collective).
NUMELS_API double relativeVelocityChange(const mesh::PolyMesh& mesh, std::span<const Vec3> now,
                                         std::span<const Vec3> before);

class NUMELS_API OuterCorrectors {
public:
    explicit OuterCorrectors(int maxPasses = 1, double tolerance = 0.0);
    /// Reads nOuterCorrectors and outerTolerance from a validated solvers section.
    static OuterCorrectors fromSolvers(const Dict& solvers);
    /// Adds nOuterCorrectors (default `passes`) and outerTolerance to a solvers spec.
    static void declare(ParamSpec& solvers, int passes);

    int maxPasses() const { return maxPasses_; }
    double tolerance() const { return tolerance_; }

    /// Starts a step.
    void begin() { pass_ = 0; lastMeasure_ = 0; }
    /// After a pass with its convergence measure: true if another pass is due.
    bool again(double measure);
    /// Passes run in this step so far.
    int passes() const { return pass_; }
    double lastMeasure() const { return lastMeasure_; }

private:
    int maxPasses_;
    double tolerance_;
    int pass_ = 0;
    double lastMeasure_ = 0;
};

}  // namespace numels::algorithm
