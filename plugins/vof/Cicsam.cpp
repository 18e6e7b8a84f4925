#include "Cicsam.hpp"

#include "fvm/Nvd.hpp"
#include "registry/Registrar.hpp"

#include <algorithm>

namespace numels::vof {

Cicsam::Cicsam(const fvm::SchemeContext&, const Dict& dict) : kGamma_(dict.get<double>("kGamma")) {
    if (!(kGamma_ >= 0.0))
        dict.fail("expected kGamma >= 0 (0 is pure ULTIMATE-QUICKEST, 1 is Ubbink's value), found " +
                      Dict::show(dict.json().at("kGamma")),
                  "kGamma");
}

ParamSpec Cicsam::parameters() {
    ParamSpec spec;
    spec.optional("kGamma", ParamType::number, 1.0, "",
                  "weight of Hyper-C against ULTIMATE-QUICKEST, >= 0: 0 never compresses, larger compresses more");
    return spec;
}

double Cicsam::faceTilde(double tildeC, double courant, double cosTheta, double kGamma) {
    if (tildeC < 0.0 || tildeC > 1.0) return tildeC;
    const double cbc = fvm::nvd::hyperC(tildeC, courant);
    const double uq = fvm::nvd::ultimateQuickest(tildeC, courant);
    // (cos(2 theta) + 1) / 2 = cos^2 theta: no trigonometry per face.
    const double gamma = std::min(kGamma * cosTheta * cosTheta, 1.0);
    return gamma * cbc + (1.0 - gamma) * uq;
}

void Cicsam::weights(const fvm::InterpolationInput& in, std::span<double> beta) const {
    const double kGamma = kGamma_;
    fvm::nvd::forEachInterfaceFace(in, beta, [kGamma](const fvm::nvd::DonorFace& face) {
        const double tildeC = face.tilde();
        if (tildeC <= 0.0 || tildeC >= 1.0) return 0.0;
        return fvm::nvd::weightFromTilde(faceTilde(tildeC, face.courant(), face.cosTheta(), kGamma), tildeC);
    });
}

namespace {
const registry::Registrar<fvm::VofScheme, Cicsam> registerCicsam{
    "CICSAM", "Ubbink's compressive scheme: Hyper-C / ULTIMATE-QUICKEST blend by interface angle",
    Cicsam::parameters()};
}  // namespace

}  // namespace numels::vof
