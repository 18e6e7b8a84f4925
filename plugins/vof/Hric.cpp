#include "Hric.hpp"

#include "fvm/Nvd.hpp"
#include "registry/Registrar.hpp"

#include <cmath>

namespace numels::vof {

Hric::Hric(const fvm::SchemeContext&, const Dict& dict)
    : lowerCourant_(dict.get<double>("lowerCourant")), upperCourant_(dict.get<double>("upperCourant")) {
    if (!(lowerCourant_ >= 0.0))
        dict.fail("expected lowerCourant >= 0, found " + Dict::show(dict.json().at("lowerCourant")), "lowerCourant");
    if (!(upperCourant_ > lowerCourant_))
        dict.fail("expected upperCourant > lowerCourant (" + Dict::show(dict.json().at("lowerCourant")) + "), found " +
                      Dict::show(dict.json().at("upperCourant")),
                  "upperCourant");
}

ParamSpec Hric::parameters() {
    ParamSpec spec;
    spec.optional("lowerCourant", ParamType::number, 0.3, "", "face Courant number below which HRIC is used in full")
        .optional("upperCourant", ParamType::number, 0.7, "", "face Courant number above which HRIC is upwind");
    return spec;
}

double Hric::faceTilde(double tildeC, double courant, double cosTheta) const {
    if (tildeC < 0.0 || tildeC > 1.0) return tildeC;
    const double bounded = tildeC < 0.5 ? 2.0 * tildeC : 1.0;
    double courantFactor = 1.0;  // how much of the HRIC value survives the Courant correction
    if (courant > upperCourant_)
        courantFactor = 0.0;
    else if (courant > lowerCourant_)
        courantFactor = (upperCourant_ - courant) / (upperCourant_ - lowerCourant_);
    return fvm::nvd::towardUpwind(bounded, tildeC, courantFactor * std::sqrt(cosTheta));
}

void Hric::weights(const fvm::InterpolationInput& in, std::span<double> beta) const {
    fvm::nvd::forEachInterfaceFace(in, beta, [this](const fvm::nvd::DonorFace& face) {
        const double tildeC = face.tilde();
        if (tildeC <= 0.0 || tildeC >= 1.0) return 0.0;
        return fvm::nvd::weightFromTilde(faceTilde(tildeC, face.courant(), face.cosTheta()), tildeC);
    });
}

namespace {
const registry::Registrar<fvm::VofScheme, Hric> registerHric{
    "HRIC", "Muzaferija & Peric's bounded downwind scheme with Courant and interface-angle corrections",
    Hric::parameters()};
}  // namespace

}  // namespace numels::vof
