#include "time/TimeControl.hpp"

#include <algorithm>
#include <cmath>

namespace numels::time {

ParamSpec TimeControl::parameters() {
    ParamSpec s;
    s.required("endTime", ParamType::number, "s", "time to stop")
        .required("deltaT", ParamType::number, "s", "time step (the first one when adjustTimeStep)")
        .required("writeInterval", ParamType::number, "s", "simulated time between writes")
        .optional("adjustTimeStep", ParamType::boolean, false, "", "adjust deltaT to keep the Courant number at maxCourant")
        .optional("maxCourant", ParamType::number, 0.5, "", "largest Courant number when adjustTimeStep")
        .optional("maxInterfaceCourant", ParamType::number, "",
                  "largest Courant number in interface cells (0.01 < alpha < 0.99) when adjustTimeStep; "
                  "interFoam's maxAlphaCo; by default maxCourant")
        .optional("maxGravityNumber", ParamType::number, 1.0, "",
                  "largest dt / t_g, t_g = sqrt(rho2 h / ((rho1 - rho2) g)) with h the smallest cell height: "
                  "a little water carried into an air cell falls back with a frequency 1/t_g, which the "
                  "explicit coupling of alpha and the flow follows only up to 2 (twoPhase)")
        .optional("maxDeltaT", ParamType::number, 1e300, "s", "largest time step when adjustTimeStep")
        .choice("writeControl", {"adjustableRunTime", "runTime"}, "adjustableRunTime",
                "adjustableRunTime: shorten steps to land on write times; runTime: keep the step and write at the "
                "first step at or past each write time (both land on endTime)");
    return s;
}

TimeControl::TimeControl(const Dict& section) {
    const Dict d = section.validated(parameters(), "time");
    deltaT_ = d.get<double>("deltaT");
    nominalDeltaT_ = deltaT_;
    endTime_ = d.get<double>("endTime");
    writeInterval_ = d.get<double>("writeInterval");
    adjust_ = d.get<bool>("adjustTimeStep");
    maxCourant_ = d.get<double>("maxCourant");
    maxDeltaT_ = d.get<double>("maxDeltaT");
    maxGravityNumber_ = d.get<double>("maxGravityNumber");
    if (!(maxGravityNumber_ > 0)) d.fail("expected a positive number", "maxGravityNumber");
    maxInterfaceCourant_ = !d.has("maxInterfaceCourant") ? maxCourant_ : d.get<double>("maxInterfaceCourant");
    if (!(maxInterfaceCourant_ > 0)) d.fail("expected a positive Courant number", "maxInterfaceCourant");
    landOnWrites_ = d.get<std::string>("writeControl") == "adjustableRunTime";
    if (!(deltaT_ > 0)) d.fail("expected a positive time step", "deltaT");
    if (!(endTime_ > 0)) d.fail("expected a positive end time", "endTime");
    if (!(writeInterval_ > 0)) d.fail("expected a positive write interval", "writeInterval");
    if (!(maxCourant_ > 0)) d.fail("expected a positive Courant number", "maxCourant");
}

void TimeControl::chooseDeltaT(double courant, double interfaceCourant, double gravityTime) {
    const double previous = deltaT_;
    if (adjust_ && (courant > 0 || interfaceCourant > 0)) {
        // OpenFOAM's rule: move towards maxCourant, growing at most 20% a step.
        const double ratio = std::min(courant > 0 ? maxCourant_ / courant : 1e300,
                                      interfaceCourant > 0 ? maxInterfaceCourant_ / interfaceCourant : 1e300);
        deltaT_ = std::min({ratio * deltaT_, (1.0 + 0.1 * ratio) * deltaT_, 1.2 * deltaT_, maxDeltaT_});
    }
    if (adjust_ && gravityTime > 0) deltaT_ = std::min(deltaT_, maxGravityNumber_ * gravityTime);
    const double target = landOnWrites_ ? std::min(nextWriteTime(), endTime_) : endTime_;
    const double left = target - time_;
    if (adjust_) {
        // Equal steps that land on the target.
        const double n = std::ceil(left / deltaT_ - 1e-9);
        if (n >= 1) deltaT_ = left / n;
        // Keep the step bit for bit when it changes by round-off only, so that
        // matrices that depend on it (the pressure equation) stay factorised.
        if (std::abs(deltaT_ - previous) <= 1e-10 * previous && left - previous * n > -1e-9 * previous)
            deltaT_ = previous;
    } else {
        // The fixed step, but never a sliver before the target: a remainder
        // under 0.1% of the step is taken into this step instead (a step of
        // 1e-8 dt throws the pressure of the projection out by 1e8).
        deltaT_ = left <= nominalDeltaT_ * (1.0 + 1e-3) ? left : nominalDeltaT_;
        shortened_ = deltaT_ < nominalDeltaT_ * (1.0 - 1e-9);  // not a round-off difference
    }
}

void TimeControl::advance() {
    time_ += deltaT_;
    ++step_;
    writeNow_ = false;
    const double tol = 1e-9 * std::max(deltaT_, 1e-300);
    // Landed on a write time or the end: take its exact value, not the sum of steps.
    if (std::abs(time_ - nextWriteTime()) <= tol) time_ = nextWriteTime();
    if (std::abs(time_ - endTime_) <= tol) time_ = endTime_;
    if (time_ >= nextWriteTime() - tol) {
        writeNow_ = true;
        writeIndex_ = static_cast<int>(std::floor((time_ + tol) / writeInterval_));
    }
    if (!running()) {
        time_ = std::max(time_, endTime_);
        writeNow_ = true;
    }
}

nlohmann::json TimeControl::state() const {
    return {{"time", time_}, {"deltaT", deltaT_}, {"step", step_}};
}

void TimeControl::restore(const nlohmann::json& state) {
    time_ = state.at("time").get<double>();
    deltaT_ = state.at("deltaT").get<double>();
    step_ = state.at("step").get<long>();
    const double tol = 1e-9 * std::max(deltaT_, 1e-300);
    writeIndex_ = static_cast<int>(std::floor((time_ + tol) / writeInterval_));
    writeNow_ = false;
}

}  // namespace numels::time
