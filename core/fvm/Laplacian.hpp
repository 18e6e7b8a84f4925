#pragma once
// The diffusion term div(gamma grad phi) of a scalar cell field, integrated
// over each cell (Gauss theorem), with a per-face coefficient gamma (nu,
// mu, 1/rho at faces: it varies with alpha) and the non-orthogonal split of
// NonOrthogonalCorrection (Jasak 1996, sec. 3.3.1.3; DESIGN.md §1: the
// paper's over-relaxed correction). Per internal face, outward from the owner,
//     F_f = gamma_f [ a_f (phi_N - phi_P) + k_f . grad(phi)_f ],
//     a_f = |Delta| / |d|,  grad(phi)_f = w grad_P + (1 - w) grad_N;
// per boundary face, with the condition's snGrad = gi phi_P + gb,
//     F_b = gamma_b [ |S_f| (gi phi_P + gb) + k_b . grad_P ]
// (k_b = 0 unless the condition fixes the value); empty patches carry none.
//
// assemble() adds the term to the *left-hand side* with the sign of
// -div(gamma grad phi), so that the matrix of a diffusion or pressure
// equation has a positive diagonal (symmetric, diagonally dominant): diag,
// upper and lower take the implicit part, source the boundary values and the
// deferred correction. apply() gives +sum_f F_f per cell (not divided by V)
// for residuals and Crank-Nicolson's old-time half: for the same phi and
// gradient, (A phi - source)[c] = -scale * apply(phi)[c].
//
// Non-orthogonal correctors (solvers.<eq>.nNonOrthogonalCorrectors = n): the
// matrix does not change between correctors, only the correction does:
//     for (int i = 0; i <= n; ++i) {
//         phi.correctBoundary();  gradient.gradientOf(phi, grad);
//         eq.setZero();  lap.assemble(gamma, phi, grad, eq);  ...solve for phi...
//     }
// (or assembleImplicit() once and addCorrection() into a fresh source each time).
//
//   "schemes": {"gradient": "Gauss", "nonOrthogonalCorrection": "overRelaxed"},
//   "solvers": {"p_rgh": {"nNonOrthogonalCorrectors": 1}}
#include "Export.hpp"
#include "Types.hpp"
#include "fvm/LduSystem.hpp"
#include "fvm/NonOrthogonalCorrection.hpp"

#include <span>

namespace numels::fields {
template <class T> class CellField;
}

namespace numels::fvm {

class GradientScheme;

class NUMELS_API Laplacian {
public:
    /// The face split is computed here, once; `gradient` gives the cell gradients
    /// where a caller passes none (it must outlive this operator).
    Laplacian(const mesh::PolyMesh& mesh, NonOrthogonalCorrection method, const GradientScheme& gradient);

    const NonOrthogonalSplit& split() const { return split_; }
    NonOrthogonalCorrection method() const { return split_.method(); }

    /// Adds scale * (-div(gamma grad phi)) to eq: implicit part and correction.
    /// gamma has one value per face (nFaces); gradPhi one per cell.
    void assemble(std::span<const double> gamma, const fields::CellField<double>& phi, std::span<const Vec3> gradPhi,
                  LduSystem& eq, double scale = 1.0) const;
    /// As above, with the gradient of phi from the operator's gradient scheme.
    void assemble(std::span<const double> gamma, const fields::CellField<double>& phi, LduSystem& eq,
                  double scale = 1.0) const;
    /// Only the implicit part (diag, upper, lower, boundary-value source).
    void assembleImplicit(std::span<const double> gamma, const fields::CellField<double>& phi, LduSystem& eq,
                          double scale = 1.0) const;
    /// Only the deferred correction, added to source (nCells); phi's conditions
    /// say which boundary faces are corrected.
    void addCorrection(std::span<const double> gamma, const fields::CellField<double>& phi,
                       std::span<const Vec3> gradPhi, std::span<double> source, double scale = 1.0) const;

    /// result[c] = sum of the face fluxes F_f of cell c (+div form, times V).
    void apply(std::span<const double> gamma, const fields::CellField<double>& phi, std::span<const Vec3> gradPhi,
               std::span<double> result) const;
    /// As above, with the gradient of phi from the operator's gradient scheme.
    void apply(std::span<const double> gamma, const fields::CellField<double>& phi, std::span<double> result) const;
    /// The face fluxes F_f themselves (owner-outward, every face; 0 on empty
    /// patches): what a projection subtracts from the predicted flux so that
    /// the corrected flux is divergence-free to the solver's tolerance.
    void faceFlux(std::span<const double> gamma, const fields::CellField<double>& phi, std::span<const Vec3> gradPhi,
                  std::span<double> flux) const;

private:
    void checkSizes(std::span<const double> gamma, const fields::CellField<double>& phi,
                    std::span<const Vec3> gradPhi, bool needsGradient, std::size_t nOut) const;
    /// The normal-gradient coefficients (gi, gb) of the condition of every
    /// boundary face outside empty patches, handed to `use(face, gi, gb)`.
    template <class Use> void forEachBoundaryGradient(const fields::CellField<double>& phi, Use&& use) const;
    /// Explicit correction flux gamma k . grad(phi)_f of an internal face.
    double correctionFlux(std::span<const double> gamma, std::span<const Vec3> gradPhi, Index f) const;
    /// The same on every boundary face it applies to (patches that fix the
    /// value), handed to `add(face, owner-outward flux)`.
    template <class Add>
    void forEachBoundaryCorrectionFlux(std::span<const double> gamma, const fields::CellField<double>& phi,
                                       std::span<const Vec3> gradPhi, Add&& add) const;

    const mesh::PolyMesh& mesh_;
    const GradientScheme& gradient_;
    NonOrthogonalSplit split_;
};

}  // namespace numels::fvm
