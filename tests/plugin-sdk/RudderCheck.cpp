// The rudder's numbers against hand values, built out of tree beside the
// plugin and run by run-sdk-test.sh (no GoogleTest in the installed package):
// a ship going ahead at 20 degrees of rudder, the same inflow from a current
// on a ship at rest, the mirror angle, a yawing ship's drift at the rudder,
// the spanwise inflow ignored, an angle table, and bad input. Exit status 1
// and one line per failed check.
#include "InputError.hpp"
#include "Rudder.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <utility>

namespace {

using numels::Vec3;
using namespace numels::body;

class UniformFlow : public FlowView {
public:
    UniformFlow(Vec3 u, double rho) : u_(std::move(u)), rho_(rho) {}
    Vec3 velocity(const Vec3&) const override { return u_; }
    double density(const Vec3&) const override { return rho_; }

private:
    Vec3 u_;
    double rho_;
};

int failures = 0;

void check(bool ok, const std::string& what) {
    if (!ok) {
        std::cout << "rudder check failed: " << what << '\n';
        ++failures;
    }
}

void checkNear(const Vec3& found, const Vec3& expected, const std::string& what) {
    const bool ok = (found - expected).norm() <= 1e-9 * (1.0 + expected.norm());
    if (!ok) {
        std::cout << "rudder check failed: " << what << ": found " << found.transpose() << ", expected "
                  << expected.transpose() << '\n';
        ++failures;
    }
}

std::unique_ptr<ForceModel> make(const std::string& json) {
    return numels::registry::Registry<ForceModel>::instance().create({"ship"}, numels::Dict::parse(json, "case.json"));
}

std::string errorOf(const std::string& json) {
    try {
        make(json);
    } catch (const numels::InputError& e) {
        return e.what();
    }
    return "";
}

constexpr double degree = std::numbers::pi / 180.0;

}  // namespace

int main() {
    const double rho = 1025.0, A = 2.0, Lambda = 1.5, CD0 = 0.01, U = 5.0;
    const Vec3 p(-40, 0, -2);
    const double fAlpha = 6.13 * Lambda / (Lambda + 2.25);  // 2.452
    check(std::abs(example::Rudder::normalForceSlope(Lambda) - 2.452) < 1e-12, "f_alpha(1.5) = 2.452");
    const double q = 0.5 * rho * U * U * A;
    const std::string common = R"("type": "rudder", "point": [-40, 0, -2], "area": 2, "aspectRatio": 1.5, "zeroLiftDrag": 0.01)";

    // Ahead at 5 m/s, delta = 20 deg: alpha = 20 deg, lift to port, drag aft.
    const auto rudder = make("{" + common + R"(, "angle": 20})");
    RigidBodyState ahead;
    ahead.velocity = Vec3(U, 0, 0);
    const double a = 20 * degree;
    const Vec3 F(-q * (CD0 + fAlpha * std::sin(a) * std::sin(a)), q * fAlpha * std::sin(a) * std::cos(a), 0);
    const Wrench w = rudder->compute(ahead, 0.0, UniformFlow(Vec3::Zero(), rho));
    checkNear(w.force, F, "ahead at 20 degrees: force");
    checkNear(w.moment, p.cross(F), "ahead at 20 degrees: moment");
    check(w.moment.z() < 0, "a positive angle turns the bow to starboard (yaw moment < 0)");
    // The inflow is relative: a current of -5 m/s on a ship at rest is the same.
    checkNear(rudder->compute(RigidBodyState{}, 0.0, UniformFlow(Vec3(-U, 0, 0), rho)).force, F, "current on a ship at rest");
    // The spanwise part of the inflow makes nothing: heaving changes no load.
    RigidBodyState heaving = ahead;
    heaving.velocity.z() = 3.0;
    checkNear(rudder->compute(heaving, 0.0, UniformFlow(Vec3::Zero(), rho)).force, F, "spanwise inflow ignored");
    // The density is the flow's at the rudder.
    checkNear(rudder->compute(ahead, 0.0, UniformFlow(Vec3::Zero(), 1.2)).force, F * (1.2 / rho), "density of the flow");

    // The mirror angle mirrors the lift.
    const auto mirror = make("{" + common + R"(, "angle": -20})");
    checkNear(mirror->compute(ahead, 0.0, UniformFlow(Vec3::Zero(), rho)).force, Vec3(F.x(), -F.y(), 0), "angle -20");

    // Straight ahead at zero angle: the profile drag alone.
    const auto straight = make("{" + common + "}");
    checkNear(straight->compute(ahead, 0.0, UniformFlow(Vec3::Zero(), rho)).force, Vec3(-q * CD0, 0, 0), "zero angle");

    // Yawing at r = 0.05 rad/s: the rudder moves at (0, -40 r, 0), so at zero angle the
    // inflow (-5, 2, 0) meets it at sin alpha = 2/sqrt(29), pushing it to port.
    RigidBodyState yawing = ahead;
    yawing.angularVelocity = Vec3(0, 0, 0.05);
    const double Uy = std::sqrt(29.0), qy = 0.5 * rho * 29.0 * A;
    const Vec3 e(-5 / Uy, 2 / Uy, 0);
    const Vec3 Fy = qy * (fAlpha * e.y() * Vec3(0, 1, 0) + CD0 * e);
    checkNear(straight->compute(yawing, 0.0, UniformFlow(Vec3::Zero(), rho)).force, Fy, "yawing ship, drift at the rudder");

    // A turned body: the force turns with it (yaw 90 deg, going ahead in body x = inertial y).
    RigidBodyState turned;
    turned.orientation = RigidBodyState::fromRollPitchYaw(Vec3(0, 0, 90 * degree));
    turned.velocity = Vec3(0, U, 0);
    const Wrench wt = rudder->compute(turned, 0.0, UniformFlow(Vec3::Zero(), rho));
    checkNear(wt.force, Vec3(-F.y(), F.x(), 0), "yawed 90 degrees: force");
    checkNear(wt.moment, turned.orientation * w.moment, "yawed 90 degrees: moment");

    // An angle table: 35 deg reached at 10 s, linear in between.
    const auto table = make("{" + common + R"(, "angle": {"table": [[0, 0], [10, 35]]}})");
    const double a5 = 17.5 * degree;
    checkNear(table->compute(ahead, 5.0, UniformFlow(Vec3::Zero(), rho)).force,
              Vec3(-q * (CD0 + fAlpha * std::sin(a5) * std::sin(a5)), q * fAlpha * std::sin(a5) * std::cos(a5), 0),
              "angle table at 5 s");

    check(errorOf(R"({"type": "rudder", "point": [0, 0, 0], "area": 0, "aspectRatio": 1})")
                  .find("area: expected a rudder area > 0") != std::string::npos,
          "zero area is an input error");
    check(errorOf(R"({"type": "rudder", "point": [0, 0, 0], "area": 1, "aspectRatio": -1})")
                  .find("aspectRatio: expected an aspect ratio") != std::string::npos,
          "negative aspect ratio is an input error");
    check(errorOf(R"({"type": "rudder", "point": [0, 0, 0], "area": 1, "aspectRatio": 1, "angel": 5})")
                  .find("did you mean \"angle\"") != std::string::npos,
          "misspelt key");
    if (failures == 0) std::cout << "rudder: all checks passed\n";
    return failures == 0 ? 0 : 1;
}
