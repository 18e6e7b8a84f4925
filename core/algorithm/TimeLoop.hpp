#pragma once
// The one time loop of every solver mode (DESIGN.md §1, §6-7). It owns what
// is not physics: time control, output, the mode's history, function objects,
// the progress line, failed steps, checkpoints and restarts. The physics is
// the SolverMode it builds from physics.model, whose stages it calls in the
// order of one step; TimeLoop::step() in TimeLoop.cpp reads as that order.
//
// A step that meets a non-finite value is undone (the saved state of its
// start comes back), that state is written to output/lastGood.vtu, and a
// RunError names the step, time, deltaT, Courant number and what went wrong.
// A SIGINT or SIGTERM (StopRequest.hpp) ends the run after the step under
// way, with its fields and a checkpoint written.
//
//   algorithm::TimeLoop loop(theCase, mesh, theCase.dir() / "output", log, restart);
//   loop.run();
#include "Export.hpp"
#include "algorithm/Case.hpp"
#include "algorithm/OuterCorrectors.hpp"
#include "algorithm/RunOutput.hpp"
#include "algorithm/SavedState.hpp"
#include "algorithm/SolverMode.hpp"
#include "fields/FieldStore.hpp"
#include "io/CsvHistory.hpp"
#include "io/Log.hpp"
#include "time/TimeControl.hpp"

#include <filesystem>
#include <memory>
#include <optional>

namespace numels::algorithm {

class NUMELS_API TimeLoop {
public:
    /// Builds the mode and checks every key; with `restart`, the state comes
    /// from `checkpointDir` (default: the output folder's sibling checkpoint/).
    /// A distributed run builds one loop per rank over the rank's local mesh
    /// (parallel/LocalMesh.hpp), rank 0 with the `wholeMesh` it writes; every
    /// rank steps together, and rank 0 writes what one process would.
    TimeLoop(const Case& c, const mesh::PolyMesh& mesh, std::filesystem::path outputDir, io::Log& log,
             bool restart = false, std::optional<std::filesystem::path> checkpointDir = std::nullopt,
             const mesh::PolyMesh* wholeMesh = nullptr);

    /// What can be checked before the mesh is built (a typo must not wait for
    /// a large mesh): the time and output sections' keys and the model's name.
    static void checkBeforeMesh(const Case& c);

    /// The time loop to endTime (or a steady state) with output and checkpoints;
    /// `header` lines open the log (version, command line, case, date).
    void run(const std::vector<std::string>& header = {});
    /// One time step without output; false once endTime or a steady state is reached.
    bool step();

    SolverMode& mode() { return *mode_; }
    const time::TimeControl& time() const { return time_; }
    const OuterCorrectors& outerCorrectors() const { return outer_; }
    /// The Courant number the last step started with.
    double courant() const { return courant_; }
    /// Wall time per stage: the mode's, then "output" (writes, histories,
    /// functions, checkpoints) and "total" of the steps run.
    std::vector<StageTime> stageTimes() const;
    long steps() const { return steps_; }
    const std::filesystem::path& checkpointDir() const { return checkpointDir_; }
    /// Writes the checkpoint of the current state now.
    void writeCheckpoint();

private:
    [[noreturn]] void stopWithLastGood(const std::string& what);
    [[noreturn]] void stopOnSignal(int signal);
    /// The signal that stops the run, agreed by every rank (0: none).
    int agreedStopSignal() const;
    void writeFields();
    void afterStep();
    void warnUnconverged();
    std::string progressLine() const;

    const Case& case_;
    const mesh::PolyMesh& mesh_;
    io::Log& log_;
    time::TimeControl time_;
    fields::FieldStore store_;
    SavedState state_;
    std::unique_ptr<SolverMode> mode_;
    RunOutput output_;
    OuterCorrectors outer_;
    std::filesystem::path checkpointDir_;
    bool restart_;
    std::unique_ptr<io::CsvHistory> history_;
    std::vector<std::unique_ptr<io::CsvHistory>> otherHistories_;  ///< the mode's others (bodies)
    double courant_ = 0, startTime_ = 0, startWall_ = 0, outputSeconds_ = 0, stepSeconds_ = 0;
    long steps_ = 0, unconverged_ = 0, shortenedSteps_ = 0;
    bool gravityWarned_ = false;
};

}  // namespace numels::algorithm
