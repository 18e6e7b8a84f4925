#include "algorithm/StopRequest.hpp"

#include <csignal>

#include <unistd.h>

namespace numels::algorithm {

namespace {
volatile std::sig_atomic_t received = 0;
extern "C" void noteSignal(int signal) {
    received = signal;
    // A second signal takes the default action, so a step that does not end
    // (a solver stuck far from convergence) can still be stopped at once.
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    static const char message[] = "\nnumels: stopping after the step under way; the signal again stops at once\n";
    [[maybe_unused]] const auto written = write(STDERR_FILENO, message, sizeof(message) - 1);
}
}  // namespace

void installStopHandlers() {
    std::signal(SIGINT, noteSignal);
    std::signal(SIGTERM, noteSignal);
}

int stopSignal() { return received; }

void clearStopSignal() { received = 0; }

std::string signalName(int signal) {
    if (signal == SIGINT) return "SIGINT";
    if (signal == SIGTERM) return "SIGTERM";
    return "signal " + std::to_string(signal);
}

}  // namespace numels::algorithm
