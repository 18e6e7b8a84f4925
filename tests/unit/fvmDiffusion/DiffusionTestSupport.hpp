#pragma once
// Manufactured-solution support for the diffusion tests: a Dirichlet
// condition that takes its values from a function of position, scalar
// fields with such conditions, an Eigen sparse LU solve of an LduSystem (the
// project's linear solvers live elsewhere), the volume-weighted L2 error and
// the deferred non-orthogonal correction loop a solver runs.
#include "DiffusionMeshes.hpp"
#include "Types.hpp"
#include "fields/CellField.hpp"
#include "fields/FieldStore.hpp"
#include "fields/PatchField.hpp"
#include "fvm/LduSystem.hpp"
#include "fvm/NonOrthogonalCorrection.hpp"

#include <cmath>
#include <functional>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <vector>

namespace numels::test {

using Function = std::function<double(const Vec3&)>;

/// Dirichlet values phi_b = exact(C_f), with fixedValue's coefficients.
class FunctionValue : public fields::PatchField<double> {
public:
    FunctionValue(const fields::PatchContext& context, const Function& exact);
    void evaluate(std::span<const double>) override {}
    void valueCoeffs(std::span<double> internal, std::span<double> boundary) const override;
    void gradientCoeffs(std::span<double> internal, std::span<double> boundary) const override;
    bool fixesValue() const override { return true; }
};

/// A field with `exact` as Dirichlet values on every patch but those named in
/// `zeroGradientPatches`, and "empty" on empty patches; cell values `initial`.
std::unique_ptr<fields::CellField<double>> makeField(const mesh::PolyMesh& mesh, const Function& exact,
                                                     const std::set<std::string>& zeroGradientPatches = {},
                                                     double initial = 0.0);
/// f at the cell centres.
std::vector<double> cellValues(const mesh::PolyMesh& mesh, const Function& f);
/// f at the face centres (a face coefficient such as gamma).
std::vector<double> faceValues(const mesh::PolyMesh& mesh, const Function& f);
/// sqrt(sum V (phi - exact(C))^2 / sum V).
double l2Error(const mesh::PolyMesh& mesh, std::span<const double> phi, const Function& exact);
/// log2(coarse / fine) for a halved mesh size.
inline double order(double coarse, double fine) { return std::log2(coarse / fine); }

/// A sparse LU factorisation of an LduSystem's matrix (factorised once).
class LduLu {
public:
    LduLu(const mesh::PolyMesh& mesh, const fvm::LduSystem& eq);
    ~LduLu();
    std::vector<double> solve(std::span<const double> rhs) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// A diffusion problem -div(gamma grad phi) = source with the exact solution.
struct Problem {
    Function exact;
    Function source;
    Function gamma = [](const Vec3&) { return 1.0; };
    std::set<std::string> zeroGradientPatches;
};

/// phi = sin(pi x) sin(pi y) + exp(x) cos(y), gamma = 1.
Problem sineProblem();
/// The same phi with gamma = 1 + x^2 / 2 + y / 4.
Problem variableGammaProblem();
/// phi = cos(pi x) exp(y): zero normal gradient on x = 0 and x = 1.
Problem neumannProblem();
/// phi = cos(pi x) cos(pi y): zero normal gradient on x = 0, x = 1 and y = 0
/// (zeroGradient there), the exact value on y = 1 (the level of phi).
Problem cosineNeumannProblem();

struct Solution {
    double l2Error = 0;
    int correctors = 0;   ///< deferred-correction solves after the first
    bool converged = false;
};

/// Solves the problem on `mesh`, iterating the deferred correction until the
/// largest change is below 1e-12 (relative) or `maxCorrectors` is reached.
/// With `gradientBoundary` (as a solver does where it corrects) the boundary
/// values after each solve use the gradient of that corrector
/// (correctBoundaryWithGradient), otherwise the cell values alone (correctBoundary).
Solution solveProblem(const mesh::PolyMesh& mesh, const Problem& problem, fvm::NonOrthogonalCorrection method,
                      const std::string& gradientScheme, int maxCorrectors = 400, bool gradientBoundary = true);

}  // namespace numels::test
