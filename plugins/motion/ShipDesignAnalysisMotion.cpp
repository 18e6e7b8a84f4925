#include "ShipDesignAnalysisMotion.hpp"

#include "registry/Registrar.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace numels::motion {

ParamSpec ShipDesignAnalysisMotion::parameters() {
    ParamSpec s;
    s.required("CofG", ParamType::vector, "m", "the centre of the roll (mesh coordinates)")
        .optional("lambda", ParamType::number, 1.0, "", "model scale 1:lambda (lengths / lambda, times / sqrt(lambda))")
        .required("rollAmax", ParamType::number, "rad", "the largest roll amplitude, at period Tpn")
        .required("rollAmin", ParamType::number, "rad", "the smallest roll amplitude")
        .required("heaveA", ParamType::number, "m", "heave amplitude (full scale)")
        .required("swayA", ParamType::number, "m", "sway amplitude (full scale)")
        .required("Q", ParamType::number, "s2", "width of the roll amplitude's peak in period")
        .required("Tp", ParamType::number, "s", "the period at t = 0 (full scale)")
        .required("Tpn", ParamType::number, "s", "the period of the largest roll (full scale)")
        .required("dTi", ParamType::number, "s", "the time over which the period changes by dTp (full scale)")
        .required("dTp", ParamType::number, "s", "the change of the period over dTi (full scale)");
    return s;
}

ShipDesignAnalysisMotion::ShipDesignAnalysisMotion(const MeshMotionContext& context, const Dict& dict)
    : centre_(dict.get<Vec3>("CofG")), rollAmax_(dict.get<double>("rollAmax")), rollAmin_(dict.get<double>("rollAmin")),
      heaveA_(dict.get<double>("heaveA")), swayA_(dict.get<double>("swayA")), Q_(dict.get<double>("Q")),
      Tp_(dict.get<double>("Tp")), Tpn_(dict.get<double>("Tpn")), dTi_(dict.get<double>("dTi")),
      dTp_(dict.get<double>("dTp")) {
    if (context.body) dict.fail("SDA moves a tank, not a body: give it as the case's motion");
    const double lambda = dict.get<double>("lambda");
    if (!(lambda > 0)) dict.fail("expected a scale > 0", "lambda");
    if (!(Tp_ > 0)) dict.fail("expected a period > 0 [s]", "Tp");
    if (!(Q_ > 0)) dict.fail("expected Q > 0", "Q");
    if (dTi_ == 0) dict.fail("expected dTi != 0", "dTi");
    if (dTp_ == 0) dict.fail("dTp = 0 (a fixed period) makes the phase 0/0; give a small dTp", "dTp");
    heaveA_ /= lambda;
    swayA_ /= lambda;
    const double time = std::sqrt(lambda);
    Tp_ /= time;
    Tpn_ /= time;
    dTi_ /= time;
    dTp_ /= time;
}

Vec3 ShipDesignAnalysisMotion::rollSwayHeave(double t) const {
    const double r = dTp_ / dTi_;
    const double period = Tp_ + r * t;
    const double w = 2.0 * std::numbers::pi / period;
    const double phase = 2.0 * std::numbers::pi * ((Tp_ / period - 1.0) + std::log(std::abs(period) / Tp_)) / r;
    const double rollA = std::max(rollAmax_ * std::exp(-(period - Tpn_) * (period - Tpn_) / (2.0 * Q_)), rollAmin_);
    const double swayPhase = phase + std::numbers::pi, heavePhase = phase + 0.5 * std::numbers::pi;
    return {rollA * std::sin(w * t + phase), swayA_ * (std::sin(w * t + swayPhase) - std::sin(swayPhase)),
            heaveA_ * (std::sin(w * t + heavePhase) - std::sin(heavePhase))};
}

MeshPlacement ShipDesignAnalysisMotion::at(double t) const {
    const Vec3 now = rollSwayHeave(t);
    const double h = 1e-6 * (Tp_ + dTp_ / dTi_ * t);
    const Vec3 rate = (rollSwayHeave(t + h) - rollSwayHeave(t - h)) / (2.0 * h);
    body::RigidBodyState s;
    s.position = centre_ + Vec3(0, now[1], now[2]);
    s.velocity = Vec3(0, rate[1], rate[2]);
    s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(now[0], Vec3::UnitX()));
    s.angularVelocity = Vec3(rate[0], 0, 0);  // about x, the same in body and inertial axes
    return {s, centre_, true};
}

namespace {
const registry::Registrar<MeshMotion, ShipDesignAnalysisMotion> registerSda{
    "SDA", "OpenFOAM's ship-design-analysis tank motion: roll, sway and heave with a sweeping period",
    ShipDesignAnalysisMotion::parameters()};
}

}  // namespace numels::motion
