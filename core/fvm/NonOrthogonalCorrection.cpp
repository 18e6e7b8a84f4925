#include "fvm/NonOrthogonalCorrection.hpp"

#include "dictionary/Suggest.hpp"
#include "mesh/NormalDistance.hpp"
#include "mesh/PolyMesh.hpp"

#include <algorithm>

namespace numels::fvm {

namespace {
constexpr const char* key = "nonOrthogonalCorrection";
// Below this cosine (about 87 degrees) the over-relaxed coefficient is capped;
// boundary faces use the same floor (mesh::flooredNormalDistance).
constexpr double minCos = mesh::minDeltaCosine;
}  // namespace

std::vector<std::string> nonOrthogonalCorrectionNames() {
    return {"minimumCorrection", "none", "orthogonalCorrection", "overRelaxed"};
}

std::string toString(NonOrthogonalCorrection method) {
    switch (method) {
    case NonOrthogonalCorrection::none: return "none";
    case NonOrthogonalCorrection::minimumCorrection: return "minimumCorrection";
    case NonOrthogonalCorrection::orthogonalCorrection: return "orthogonalCorrection";
    case NonOrthogonalCorrection::overRelaxed: return "overRelaxed";
    }
    return "?";
}

NonOrthogonalCorrection parseNonOrthogonalCorrection(const std::string& name, const Dict& where) {
    for (auto m : {NonOrthogonalCorrection::none, NonOrthogonalCorrection::minimumCorrection,
                   NonOrthogonalCorrection::orthogonalCorrection, NonOrthogonalCorrection::overRelaxed})
        if (toString(m) == name) return m;
    const auto names = nonOrthogonalCorrectionNames();
    where.fail("unknown non-orthogonal correction \"" + name + "\";" + dictionary::didYouMean(name, names) +
               "\n  valid choices: " + dictionary::joinNames(names));
}

NonOrthogonalCorrection readNonOrthogonalCorrection(const Dict& schemes) {
    const std::string name = schemes.getOr<std::string>(key, "overRelaxed");
    return parseNonOrthogonalCorrection(name, schemes.has(key) ? schemes.sub(key) : schemes);
}

void declareNonOrthogonalCorrection(ParamSpec& schemesSpec, const std::string& defaultMethod) {
    schemesSpec.choice(key, nonOrthogonalCorrectionNames(), defaultMethod,
                       "diffusion on non-orthogonal faces: split S_f = Delta + k, k explicit");
}

NonOrthogonalSplit::NonOrthogonalSplit(const mesh::PolyMesh& mesh, NonOrthogonalCorrection method)
    : method_(method), implicitCoeffs_(mesh.nInternalFaces(), 0.0), k_(mesh.nFaces(), Vec3::Zero()) {
    const auto& g = mesh.geometry();
    const bool correct = corrects();
    for (Index f = 0; f < mesh.nInternalFaces(); ++f) {
        const double magD = g.d[f].norm();
        const double cosTheta = std::max(g.Sf[f].dot(g.d[f]) / (g.magSf[f] * magD), minCos);
        double coeff = g.magSf[f] / (magD * cosTheta);  // overRelaxed and none
        if (method == NonOrthogonalCorrection::orthogonalCorrection) coeff = g.magSf[f] / magD;
        if (method == NonOrthogonalCorrection::minimumCorrection) coeff = g.magSf[f] * cosTheta / magD;
        implicitCoeffs_[f] = coeff;
        if (correct) k_[f] = g.Sf[f] - coeff * g.d[f];
    }
    if (!correct) return;
    // Same 1 / (n . d) as PatchField::deltaCoeff, so that k_b completes the
    // condition's own snGrad.
    for (Index f = mesh.nInternalFaces(); f < mesh.nFaces(); ++f) {
        const double nd = mesh::flooredNormalDistance(g.Sf[f], g.magSf[f], g.d[f]);
        k_[f] = g.Sf[f] - (g.magSf[f] / nd) * g.d[f];
    }
}

}  // namespace numels::fvm
