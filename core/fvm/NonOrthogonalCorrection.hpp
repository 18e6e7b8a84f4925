#pragma once
// The non-orthogonal split of a face area vector for diffusion (Jasak 1996,
// PhD thesis, sec. 3.3.1.3; Ferziger & Peric, sec. 8.6): on internal face f
// with d = C_N - C_P,
//     S_f = Delta + k,   Delta parallel to d,
//     S_f . grad(phi)_f ~ |Delta| (phi_N - phi_P) / |d|   (implicit)
//                        + k . grad(phi)_f                 (explicit, deferred)
// and the choice of Delta (schemes.nonOrthogonalCorrection; DESIGN.md §1
// asks for over-relaxed, the default):
//     minimumCorrection     Delta = (d . S_f / |d|^2) d
//     orthogonalCorrection  Delta = |S_f| d / |d|
//     overRelaxed           Delta = |S_f|^2 / (d . S_f) d
//     none                  the over-relaxed implicit part |S_f| / (n . d)
//                           with no correction (k = 0): exact on orthogonal
//                           meshes, inconsistent (an O(1) error) on skewed ones.
// Deferred correctors (the explicit part from the previous iterate) converge
// for overRelaxed up to 45 degrees and beyond; measured on uniformly skewed
// meshes, minimumCorrection diverges from about 35 degrees and
// orthogonalCorrection from about 40: its implicit part is too weak.
// cos(angle(d, S_f)) is bounded below by 0.05 (OpenFOAM's nonOrthDeltaCoeffs)
// so that a face near 90 degrees gives a large, finite coefficient.
//
// Boundary faces: a condition's gradientCoeffs use 1 / (n . d) with
// d = C_f - C_P (PatchField::deltaCoeff; n . d floored at 0.05 |d| as on
// internal faces, mesh/NormalDistance.hpp), which is the over-relaxed Delta;
// where the condition fixes the value (fixedValue) its snGrad is a difference
// across d and needs k_b = S_f - |S_f| d / (n . d) times the owner gradient;
// where it prescribes the gradient (zeroGradient) it needs none. Every method
// but "none" corrects boundary faces that way.
//
//   "schemes": {"gradient": "Gauss", "nonOrthogonalCorrection": "overRelaxed"}
#include "Export.hpp"
#include "Types.hpp"
#include "dictionary/Dict.hpp"

#include <string>
#include <vector>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::fvm {

enum class NonOrthogonalCorrection { none, minimumCorrection, orthogonalCorrection, overRelaxed };

/// "none", "minimumCorrection", "orthogonalCorrection", "overRelaxed" (sorted).
NUMELS_API std::vector<std::string> nonOrthogonalCorrectionNames();
NUMELS_API std::string toString(NonOrthogonalCorrection method);
/// Parse a name; an unknown one is an InputError at `where` with "did you mean".
NUMELS_API NonOrthogonalCorrection parseNonOrthogonalCorrection(const std::string& name, const Dict& where);
/// schemes.nonOrthogonalCorrection, "overRelaxed" when absent (the default is noted for the log).
NUMELS_API NonOrthogonalCorrection readNonOrthogonalCorrection(const Dict& schemes);
/// Adds the nonOrthogonalCorrection choice to the ParamSpec of the schemes section.
NUMELS_API void declareNonOrthogonalCorrection(ParamSpec& schemesSpec, const std::string& defaultMethod = "overRelaxed");

/// The split of every face, computed once per mesh (body-frame geometry).
class NUMELS_API NonOrthogonalSplit {
public:
    NonOrthogonalSplit(const mesh::PolyMesh& mesh, NonOrthogonalCorrection method);

    NonOrthogonalCorrection method() const { return method_; }
    /// False for "none": there is no explicit part to add.
    bool corrects() const { return method_ != NonOrthogonalCorrection::none; }
    /// |Delta| / |d| [m] per internal face: the implicit flux is gamma * this * (phi_N - phi_P).
    const std::vector<double>& implicitCoeffs() const { return implicitCoeffs_; }
    /// k [m2] per face (internal, then boundary as described above); all zero for "none".
    const std::vector<Vec3>& correctionVectors() const { return k_; }

private:
    NonOrthogonalCorrection method_;
    std::vector<double> implicitCoeffs_;
    std::vector<Vec3> k_;
};

}  // namespace numels::fvm
