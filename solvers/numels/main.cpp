// numels: the command line (DESIGN.md §6). Reads the arguments, loads the
// plugins and hands the case to the commands; no physics here.
#include "Commands.hpp"

#include "InputError.hpp"
#include "algorithm/StopRequest.hpp"
#include "parallel/Communicator.hpp"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include <unistd.h>

namespace {

// OpenMP reads its wait policy once, when libgomp loads (before main). Its
// default spins at every barrier, which on a machine with other work on its
// cores (a descheduled partner thread) made 2-thread runs up to 90 times
// slower than 1 thread here; passive waiting costs a few microseconds a
// parallel loop instead. So a run on several threads restarts itself once
// with OMP_WAIT_POLICY=passive unless the user chose a policy.
void passiveWaitingForThreads(char** argv) {
    if (std::getenv("OMP_WAIT_POLICY") || !argv[1] || std::strcmp(argv[1], "run") != 0) return;
    bool threaded = false;
    for (char** a = argv + 2; *a; ++a) {
        const std::string s = *a;
        const std::string n = s == "--threads" && a[1] ? a[1] : s.rfind("--threads=", 0) == 0 ? s.substr(10) : "";
        if (!n.empty()) threaded = n != "1";
    }
    if (!threaded) return;
    setenv("OMP_WAIT_POLICY", "passive", 0);
    execv("/proc/self/exe", argv);  // returns only on failure: then run with the default policy
}

// Every rank of a distributed run meets the same input error, stop or signal
// (they are decided together); rank 0 says it once.
bool speaksForTheRun() {
    try {
        return !numels::parallel::launchedByMpi() || numels::parallel::world().master();
    } catch (...) {  // no communicator to ask
        return true;
    }
}

}  // namespace

int main(int argc, char** argv) {
    passiveWaitingForThreads(argv);
    try {
        return numels::cli::dispatch(argc, argv);
    } catch (const numels::algorithm::StopRequested& e) {
        if (speaksForTheRun()) std::cerr << "numels: run stopped by " << e.what() << '\n';
        return 128 + e.signal();
    } catch (const numels::InputError& e) {
        if (speaksForTheRun()) std::cerr << "numels: " << e.what() << '\n';
        return 2;
    } catch (const numels::RunError& e) {
        if (speaksForTheRun()) std::cerr << "numels: run stopped: " << e.what() << '\n';
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "numels: internal error: " << e.what() << '\n';
        return 4;
    }
}
