#pragma once
// The normalised-variable framework (Leonard 1988; on unstructured meshes
// Jasak 1996, sec. 3.3.2) shared by the convection and VoF schemes. With
// donor C, acceptor D and a far-upwind value estimated from the donor
// gradient, phi_U = phi_D - 2 grad(phi)_C . d_CD,
//     phiTilde_C = 1 - (phi_D - phi_C) / (2 grad(phi)_C . d_CD).
// A scheme maps phiTilde_C to phiTilde_f; the donor/acceptor weight is
//     beta = (phiTilde_f - phiTilde_C) / (1 - phiTilde_C).
#include "Types.hpp"
#include "fvm/FaceInterpolation.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Threads.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <utility>

namespace numels::fvm::nvd {

/// Normalised donor value; outside (0, 1) the profile is not monotone there.
inline double phiTildeDonor(double phiC, double phiD, const Vec3& gradC, const Vec3& dCD) {
    const double twiceGradD = 2.0 * gradC.dot(dCD);
    const double jump = phiD - phiC;
    if (std::abs(twiceGradD) <= 1e-300) return std::abs(jump) <= 1e-300 ? 0.0 : -1.0;
    return 1.0 - jump / twiceGradD;
}

/// Donor/acceptor weight from normalised face and donor values.
inline double weightFromTilde(double tildeF, double tildeC) {
    const double denom = 1.0 - tildeC;
    if (std::abs(denom) <= 1e-12) return 0.0;
    return std::clamp((tildeF - tildeC) / denom, 0.0, 1.0);
}

/// The linear (central) weight toward the acceptor on face f: 1 - w_donor.
inline double linearWeight(double ownerWeight, bool ownerIsDonor) {
    return ownerIsDonor ? 1.0 - ownerWeight : ownerWeight;
}

/// TVD gradient ratio on an unstructured mesh (OpenFOAM's NVDTVD::r):
///     r = 2 (d_CD . grad(phi)_C) / (phi_D - phi_C) - 1,
/// equal to phiTilde_C / (1 - phiTilde_C). |r| is capped near 2000 so that a
/// small jump gives no infinity. With no jump at all any weight gives the same
/// face value; r = 0 (upwind) then, as phiTildeDonor does, which keeps an
/// implicit matrix diagonally dominant.
inline double gradientRatio(double phiC, double phiD, double gradDotD) {
    const double jump = phiD - phiC;
    if (jump == 0.0) return 0.0;
    if (std::abs(gradDotD) >= 1000.0 * std::abs(jump)) {
        const double sign = (gradDotD >= 0.0) == (jump >= 0.0) ? 1.0 : -1.0;
        return 2000.0 * sign - 1.0;
    }
    return 2.0 * gradDotD / jump - 1.0;
}

/// Hyper-C (Leonard 1991): the downwind-most face value the explicit
/// convection boundedness criterion allows at face Courant number Co,
/// min(1, phiTilde_C / Co) for 0 <= phiTilde_C <= 1, upwind otherwise.
inline double hyperC(double tildeC, double courant) {
    if (tildeC < 0.0 || tildeC > 1.0) return tildeC;
    return tildeC < courant ? tildeC / courant : 1.0;  // also Co = 0: fully downwind
}

/// ULTIMATE-QUICKEST (Leonard 1991): QUICKEST limited by Hyper-C,
/// min((8 Co t + (1 - Co)(6 t + 3)) / 8, hyperC) for 0 <= t <= 1, upwind otherwise.
inline double ultimateQuickest(double tildeC, double courant) {
    if (tildeC < 0.0 || tildeC > 1.0) return tildeC;
    const double quickest = (8.0 * courant * tildeC + (1.0 - courant) * (6.0 * tildeC + 3.0)) / 8.0;
    return std::min(quickest, hyperC(tildeC, courant));
}

/// Move a normalised face value toward upwind (phiTilde_f = phiTilde_C):
/// factor 1 keeps it, 0 gives upwind.
inline double towardUpwind(double tildeF, double tildeC, double factor) { return tildeC + factor * (tildeF - tildeC); }

/// One internal face seen from its donor, as an NVD face rule reads it. The
/// donor C is the owner when flux >= 0 (a zero flux counts as from the owner),
/// else the neighbour; the acceptor D is the other cell.
struct DonorFace {
    double phiC;         ///< donor value
    double phiD;         ///< acceptor value
    const Vec3& gradC;   ///< donor gradient
    Vec3 dCD;            ///< donor centre to acceptor centre
    double linear;       ///< central weight toward the acceptor, 1 - w_donor
    double absFlux;      ///< |F| [m3/s]
    double donorVolume;  ///< V_C [m3]
    double deltaT;       ///< [s]

    /// Normalised donor value phiTilde_C.
    double tilde() const { return phiTildeDonor(phiC, phiD, gradC, dCD); }
    /// Face Courant number |F| dt / V_C.
    double courant() const {
        const double v = std::abs(donorVolume);
        return v > 0.0 ? absFlux * deltaT / v : 0.0;
    }
    /// |cos| of the angle between the donor gradient (interface normal) and
    /// d_CD; 0 for a zero gradient (no interface, no direction).
    double cosTheta() const {
        const double mags = gradC.norm() * dCD.norm();
        return mags > 0.0 ? std::min(1.0, std::abs(gradC.dot(dCD)) / mags) : 0.0;
    }
};

/// Throws std::invalid_argument when the arrays do not fit the mesh
/// (a programming error, checked once per call, not per face).
inline void checkSizes(const InterpolationInput& in, std::span<const double> beta, bool needsGradient) {
    const auto nCells = static_cast<std::size_t>(in.mesh.nCells());
    const auto nInternal = static_cast<std::size_t>(in.mesh.nInternalFaces());
    if (beta.size() != nInternal || in.flux.size() < nInternal || in.phi.size() < nCells ||
        (needsGradient && in.grad.size() < nCells))
        throw std::invalid_argument("face interpolation: beta, flux, phi or grad does not match the mesh sizes");
}

/// A jump between donor and acceptor a VoF scheme treats as none: upwinding
/// it changes the face value by less than this. The values a compressive
/// scheme leaves far from the interface (1e-30 and less) would otherwise make
/// nearly every face an interface face, each with the full NVD arithmetic.
inline constexpr double uniformJump = 1e-12;

namespace detail {
template <bool skipUniform, class FaceRule>
inline void donorFaceLoop(const InterpolationInput& in, std::span<double> beta, FaceRule&& rule) {
    checkSizes(in, beta, true);
    const mesh::MeshGeometry& g = in.mesh.geometry();
    const auto& own = in.mesh.owner();
    const auto& nei = in.mesh.neighbour();
    const Index nInternal = in.mesh.nInternalFaces();
    parallel::forEach(nInternal, [&](Index f) {
        const double flux = in.flux[f];
        const bool ownerIsDonor = flux >= 0.0;
        const Index c = ownerIsDonor ? own[f] : nei[f];
        const Index a = ownerIsDonor ? nei[f] : own[f];
        if constexpr (skipUniform) {
            if (std::abs(in.phi[c] - in.phi[a]) <= uniformJump) {
                beta[f] = 0.0;
                return;
            }
        }
        const DonorFace face{in.phi[c],
                             in.phi[a],
                             in.grad[c],
                             ownerIsDonor ? Vec3(g.d[f]) : Vec3(-g.d[f]),
                             linearWeight(g.w[f], ownerIsDonor),
                             std::abs(flux),
                             g.V[c],
                             in.deltaT};
        beta[f] = rule(face);
    });
}
}  // namespace detail

/// The loop every NVD scheme shares: for each internal face find donor and
/// acceptor by the flux sign and set beta[f] = rule(DonorFace). `rule` is
/// inlined (a lambda or function object), so there is no virtual call per face.
template <class FaceRule>
inline void forEachDonorFace(const InterpolationInput& in, std::span<double> beta, FaceRule&& rule) {
    detail::donorFaceLoop<false>(in, beta, std::forward<FaceRule>(rule));
}

/// forEachDonorFace for a rule that may take the upwind weight 0 wherever
/// donor and acceptor differ by at most uniformJump (the VoF schemes: with
/// equal values phiTilde_C is 0 or 1 and the rule gives 0 anyway). Such
/// faces, nearly all of a volume fraction's, skip the gradient, the geometry
/// and the NVD arithmetic.
template <class FaceRule>
inline void forEachInterfaceFace(const InterpolationInput& in, std::span<double> beta, FaceRule&& rule) {
    detail::donorFaceLoop<true>(in, beta, std::forward<FaceRule>(rule));
}

}  // namespace numels::fvm::nvd
