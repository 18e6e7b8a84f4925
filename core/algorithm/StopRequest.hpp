#pragma once
// A run stopped by the user (Ctrl-C: SIGINT) or the system (SIGTERM, e.g. a
// batch queue's time limit): the handlers only note the signal; the time loop
// looks at the note after each whole step, writes the fields, the histories'
// last rows and a checkpoint, says so, and ends with StopRequested, which
// main turns into the exit status 128 + signal (130, 143), as shells do. The
// first signal says on stderr that the run stops after the step; a second
// one takes the signal's default action and ends the process at once.
// Installed by `numels run`; a library user who does not install them keeps
// the default behaviour of the signals.
#include "Export.hpp"

#include <stdexcept>
#include <string>

namespace numels::algorithm {

/// Installs the SIGINT and SIGTERM handlers.
NUMELS_API void installStopHandlers();
/// The signal received since installation, 0 if none.
NUMELS_API int stopSignal();
/// Forget a received signal (tests).
NUMELS_API void clearStopSignal();
/// "SIGINT", "SIGTERM".
NUMELS_API std::string signalName(int signal);

class NUMELS_API StopRequested : public std::runtime_error {
public:
    StopRequested(const std::string& message, int signal) : std::runtime_error(message), signal_(signal) {}
    int signal() const { return signal_; }

private:
    int signal_;
};

}  // namespace numels::algorithm
