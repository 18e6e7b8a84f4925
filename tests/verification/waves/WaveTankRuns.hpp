// cases/waveTank made to measure: a 2-D tank of depth h with a regular wave
// generated at x = 0 (waveAlpha, waveVelocity), `tank` wavelengths of gauges
// and an absorbing zone of `zone` wavelengths before the end wall, meshed by
// a few numbers (cells a wavelength, cells a wave height in a band of +-H
// about still water, graded to the bottom and the top), and the gauges'
// records analysed with waves/WaveAnalysis.hpp:
//  * the wavelength from the phases along the gauges, against the dispersion relation;
//  * the amplitude loss per wavelength from ln A along the gauges;
//  * the incident and reflected amplitudes from the gauges of the last two
//    wavelengths before the zone (Mansard & Funke's least squares, Goda & Suzuki's for two);
//  * the water volume's relative change from the phaseVolume history.
// The time step is held to time.maxGravityNumber (2 by default here): past
// it the waves grow along the tank (README.md, cases/waveTank).
// Time windows: a gauge is analysed from the time the wave's front (group
// velocity) has passed it by two periods; the reflection from the time a
// wave reflected at the zone's start is back at the first gauge of the pair.
#pragma once
#include "CaseRunner.hpp"
#include "waves/Dispersion.hpp"
#include "waves/WaveAnalysis.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace numels::verification::waveTank {

constexpr double g = 9.81, pi = std::numbers::pi;

struct Tank {
    std::string theory = "airy";
    double depth = 0.4, wavelength = 2.5132741228718345, height = 0.025;  ///< [m]; kh = 1, H/lambda = 0.01
    int cellsPerWavelength = 30, cellsPerHeight = 10;
    double tank = 6, zone = 2;   ///< wavelengths of gauges, and of the zone (0: none, the end wall reflects)
    std::string zoneType = "relaxation";  ///< or "verticalDamping" (its default f1, f2)
    double rate = 10;                     ///< of the relaxation zone [1/s]
    double maxGravityNumber = 2;
    double periods = 0;          ///< the run's length; 0: until the reflection window holds 4 periods

    double k() const { return 2 * pi / wavelength; }
    double omega() const { return waves::angularFrequency(k(), depth, g); }
    double period() const { return 2 * pi / omega(); }
    double groupVelocity() const {
        const double kh = k() * depth;
        return 0.5 * omega() / k() * (1 + 2 * kh / std::sinh(2 * kh));
    }
    double ramp() const { return 2 * period(); }
    double firstGauge() const { return wavelength; }
    double zoneStart() const { return tank * wavelength; }
    /// When the reflection from the zone's start has come back to the first gauge.
    double reflectionStart() const {
        return ramp() + (2 * zoneStart() - firstGauge()) / groupVelocity() + period();
    }
    double endTime() const { return periods > 0 ? periods * period() : reflectionStart() + 4 * period(); }
    std::vector<double> gauges() const {
        std::vector<double> x;
        // To the zone's start, but not on the end wall of a tank without a zone.
        const double last = zone > 0 ? zoneStart() + 1e-9 : zoneStart() - 0.1 * wavelength;
        for (double xi = firstGauge(); xi <= last; xi += 0.25 * wavelength) x.push_back(xi);
        return x;
    }
};

/// A block of the tank's mesh from y0 to y1 with n cells along y and the given grading (last / first).
inline nlohmann::json block(double length, int nx, double y0, double y1, int ny, double grading,
                            const nlohmann::json& patches) {
    return {{"min", {0, y0, 0}}, {"max", {length, y1, 0.05}}, {"cells", {nx, ny, 1}},
            {"grading", {1, grading, 1}}, {"patches", patches}};
}

/// Cells n and grading r (largest / smallest) that take a graded block of
/// height L from cells of `fine` (next to the band) by 20 % a cell to `coarse` at most.
inline std::pair<int, double> graded(double L, double fine, double coarse) {
    const double q = 1.2;
    int n = static_cast<int>(std::ceil(std::log(1 + L * (q - 1) / fine) / std::log(q)));
    n = std::max(n, 2);
    const double r = std::min(std::pow(q, n - 1), coarse / fine);
    return {n, std::max(r, 1.0)};
}

inline std::vector<std::string> overrides(const Tank& t) {
    using nlohmann::json;
    const double H = t.height, L = (t.tank + t.zone) * t.wavelength;
    const int nx = static_cast<int>(std::lround((t.tank + t.zone) * t.cellsPerWavelength));
    const double dz = H / t.cellsPerHeight, dx = t.wavelength / t.cellsPerWavelength, air = 0.1 * t.wavelength;
    const auto [nBottom, rBottom] = graded(t.depth - H, dz, dx);
    const auto [nAir, rAir] = graded(air, dz, dx);
    const json sides = {{"x-", "inlet"}, {"x+", "end"}, {"z-", "frontAndBack"}, {"z+", "frontAndBack"}};
    json bottomSides = sides, topSides = sides;
    bottomSides["y-"] = "bottom";
    topSides["y+"] = "atmosphere";
    json mesh = {{"type", "block"},
                 {"blocks", {block(L, nx, -t.depth, -H, nBottom, 1 / rBottom, bottomSides),
                             block(L, nx, -H, H, 2 * t.cellsPerHeight, 1, sides),
                             block(L, nx, H, H + air, nAir, rAir, topSides)}},
                 {"patches", {{"inlet", {{"type", "patch"}}}, {"end", {{"type", "wall"}}},
                              {"bottom", {{"type", "wall"}}}, {"atmosphere", {{"type", "patch"}}},
                              {"frontAndBack", {{"type", "empty"}}}}}};
    json wave = {{"type", t.theory}, {"height", H}, {"wavelength", t.wavelength}, {"depth", t.depth},
                 {"ramp", t.ramp()}};
    json points = json::array();
    for (double x : t.gauges()) points.push_back({x, 0, 0.025});
    json functions = {{{"type", "interfaceHeight"}, {"name", "gauges"}, {"points", points}},
                      {{"type", "phaseVolume"}, {"name", "water"}}};
    std::vector<std::string> o{"mesh=" + mesh.dump(), "wave=" + wave.dump(), "output.functions=" + functions.dump(),
                               "time.endTime=" + exactNumber(t.endTime()),
                               "time.maxGravityNumber=" + exactNumber(t.maxGravityNumber),
                               "time.writeInterval=" + exactNumber(t.endTime())};
    if (t.zone > 0) {
        json zone = {{"type", t.zoneType}, {"from", {t.zoneStart(), 0, 0}}, {"to", {L, 0, 0}}};
        if (t.zoneType == "relaxation") {
            zone["target"] = "stillWater";
            zone["rate"] = t.rate;
        }
        const json zones = {{"outlet", zone}};
        o.push_back("zones=" + zones.dump());
    } else {
        o.push_back("zones={}");
    }
    return o;
}

struct TankResult {
    std::vector<double> x, amplitude;  ///< first harmonic at each gauge [m]
    double wavelengthRatio = 0;        ///< measured / dispersion relation
    double lossPerWavelength = 0;
    double incident = 0, reflection = 0;  ///< incident amplitude [m] and K_R before the zone
    double volumeChange = 0;              ///< relative, at the end
    int steps = 0;
    double cells = 0;
};

inline TankResult runTank(const Tank& t) {
    TwoPhaseRun run("waveTank", overrides(t));
    run.loop->run();  // with the output: the gauges' histories
    TankResult r;
    r.cells = static_cast<double>(run.mesh->nCells());
    const auto table = ReferenceTable::read(run.outputDir / "history" / "gauges.csv");
    const auto time = table.column("t [s]");
    r.steps = static_cast<int>(time.size()) - 1;
    const double T = t.period(), end = t.endTime();
    std::vector<waves::Harmonic> harmonics, pair;
    std::vector<double> phases, pairX;
    const auto xs = t.gauges();
    for (std::size_t j = 0; j < xs.size(); ++j) {
        const auto eta = table.column("h@" + std::to_string(j) + " [m]");
        // The incident wave alone (before the reflection is back) where that
        // leaves two periods, else to the end; a gauge the wave reached less
        // than two periods before the end is left out.
        const double from = t.ramp() + xs[j] / t.groupVelocity() + 2 * T;
        const double to = std::min(end, t.reflectionStart());
        if (end - from < 2 * T) continue;
        const auto h = waves::fitHarmonic(time, eta, t.omega(), from, to > from + 2 * T ? to : end);
        r.x.push_back(xs[j]);
        r.amplitude.push_back(h.amplitude);
        phases.push_back(h.phase);
        if (xs[j] >= t.zoneStart() - 2 * t.wavelength - 1e-9 && end > t.reflectionStart() + 2 * T) {
            pair.push_back(waves::fitHarmonic(time, eta, t.omega(), t.reflectionStart(), end));
            pairX.push_back(xs[j]);
        }
    }
    r.wavelengthRatio = t.k() / waves::wavenumberFromPhases(r.x, phases, t.k());
    r.lossPerWavelength = waves::lossPerWavelength(r.x, r.amplitude, t.wavelength);
    if (pair.size() >= 2) {
        const auto s = waves::separateReflection(pairX, pair, t.k());
        r.incident = s.incident;
        r.reflection = s.coefficient();
    }
    const auto water = ReferenceTable::read(run.outputDir / "history" / "water.csv");
    r.volumeChange = water.column("relative change").back();
    return r;
}

}  // namespace numels::verification::waveTank
