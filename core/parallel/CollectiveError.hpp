#pragma once
// A failure one rank finds must stop every rank, or the others wait forever
// in their next collective call. Each rank says what it found ("" for
// nothing); every rank gets the first rank's non-empty message and throws.
//   std::string found = firstNonFinite(...);   // this rank's cells
//   parallel::throwIfAny<RunError>(mesh.communicator(), found);
#include "Export.hpp"
#include "parallel/Communicator.hpp"

#include <string>

namespace numels::parallel {

/// The message of the lowest rank whose `local` is not empty, on every rank
/// ("" if none); collective.
NUMELS_API std::string firstMessage(const Communicator& comm, const std::string& local);

/// Throws Error(message) on every rank if any rank's `local` is not empty.
template <class Error> void throwIfAny(const Communicator& comm, const std::string& local) {
    const std::string message = firstMessage(comm, local);
    if (!message.empty()) throw Error(message);
}

}  // namespace numels::parallel
