#pragma once
// Time control from the "time" section: fixed or Courant-adjusted time
// steps that land exactly on write times (writeControl adjustableRunTime,
// the default) or keep their length and write at the first step past each
// write time (runTime); both land on endTime.
//   "time": {"endTime": 2, "deltaT": 1e-3, "adjustTimeStep": true, "maxCourant": 0.5, "writeInterval": 0.25}
#include "Export.hpp"
#include "dictionary/Dict.hpp"

#include <nlohmann/json.hpp>

namespace numels::time {

class NUMELS_API TimeControl {
public:
    explicit TimeControl(const Dict& timeSection);
    static ParamSpec parameters();

    double time() const { return time_; }
    double deltaT() const { return deltaT_; }
    long step() const { return step_; }
    double endTime() const { return endTime_; }
    double maxCourant() const { return maxCourant_; }
    double maxInterfaceCourant() const { return maxInterfaceCourant_; }
    bool adjustable() const { return adjust_; }
    bool running() const { return time_ < endTime_ - 1e-12 * std::max(1.0, endTime_); }

    /// Choose the next step from the Courant numbers the current deltaT gives,
    /// everywhere and in interface cells (adjustTimeStep), then shorten it to
    /// land on the next write or end time.
    /// `gravityTime` is the interface gravity time scale t_g of a two-phase run
    /// (0: none), which caps the step at maxGravityNumber t_g.
    void chooseDeltaT(double courantAtCurrentDeltaT, double interfaceCourantAtCurrentDeltaT = 0,
                      double gravityTime = 0);
    double maxGravityNumber() const { return maxGravityNumber_; }
    /// True when the last chooseDeltaT shortened a fixed step to land on a
    /// write or end time (time.writeControl adjustableRunTime), for the log.
    bool shortenedFixedStep() const { return shortened_; }
    /// Whether steps are shortened to land on write times (writeControl adjustableRunTime) or on endTime only.
    bool landsOnWriteTimes() const { return landOnWrites_; }
    /// t += deltaT.
    void advance();
    /// True when the time just reached is a write time (or the end).
    bool writeTime() const { return writeNow_; }
    int writeIndex() const { return writeIndex_; }

    /// What a checkpoint keeps: time, step count and the current deltaT.
    nlohmann::json state() const;
    /// Continue from state(); endTime, writeInterval and the nominal deltaT are
    /// the case's (a restart may extend endTime), the write index follows from the time.
    void restore(const nlohmann::json& state);

private:
    double nextWriteTime() const { return (writeIndex_ + 1) * writeInterval_; }

    double time_ = 0, deltaT_, nominalDeltaT_, endTime_, writeInterval_, maxCourant_, maxInterfaceCourant_, maxGravityNumber_, maxDeltaT_;
    bool adjust_, landOnWrites_ = true, shortened_ = false;
    long step_ = 0;
    int writeIndex_ = 0;
    bool writeNow_ = false;
};

}  // namespace numels::time
