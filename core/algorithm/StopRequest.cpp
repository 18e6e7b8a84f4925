#include "algorithm/StopRequest.hpp"

#include <csignal>

namespace numels::algorithm {

namespace {
volatile std::sig_atomic_t received = 0;
extern "C" void noteSignal(int signal) { received = signal; }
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
