#include "algorithm/OuterCorrectors.hpp"

#include <algorithm>

#include "dictionary/Dict.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"

namespace numels::algorithm {

double relativeVelocityChange(const mesh::PolyMesh& mesh, std::span<const Vec3> now, std::span<const Vec3> before) {
    double m[2] = {0, 0};  // max |U - U_before|, max |U|
    for (Index c = 0; c < mesh.nOwnedCells(); ++c) {
        m[0] = std::max(m[0], (now[c] - before[c]).norm());
        m[1] = std::max(m[1], now[c].norm());
    }
    mesh.communicator().max(m);
    return m[1] > 0 ? m[0] / m[1] : 0.0;
}

OuterCorrectors::OuterCorrectors(int maxPasses, double tolerance) : maxPasses_(maxPasses), tolerance_(tolerance) {}

void OuterCorrectors::declare(ParamSpec& solvers, int passes) {
    solvers
        .optional("nOuterCorrectors", ParamType::integer, passes, "",
                  "passes of the step's coupled stages (predictor and projection) at most")
        .optional("outerTolerance", ParamType::number, 0.0, "",
                  "stop the passes early when the step's outer residual falls below this (0: run them all)");
}

OuterCorrectors OuterCorrectors::fromSolvers(const Dict& solvers) {
    const int n = solvers.get<int>("nOuterCorrectors");
    const double tol = solvers.get<double>("outerTolerance");
    if (n < 1) solvers.fail("expected at least 1", "nOuterCorrectors");
    if (!(tol >= 0)) solvers.fail("expected 0 or more", "outerTolerance");
    return OuterCorrectors(n, tol);
}

bool OuterCorrectors::again(double measure) {
    ++pass_;
    lastMeasure_ = measure;
    if (pass_ >= maxPasses_) return false;
    // The first pass has nothing to compare with: its measure is the change
    // from the old time level, never a convergence.
    return !(pass_ > 1 && tolerance_ > 0 && measure < tolerance_);
}

}  // namespace numels::algorithm
