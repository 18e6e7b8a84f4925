#pragma once
// Work that only rank 0 of a distributed run does (making folders, writing
// files), with its failure shared: whatever it throws there is thrown on
// every rank too, an InputError as an InputError and anything else as a
// RunError, with the same message, so that no rank waits in a collective
// call for one that has stopped. On one process the work just runs.
//   onMaster(mesh.communicator(), [&] { std::filesystem::create_directories(folder); });
#include "parallel/Communicator.hpp"

#include <functional>

namespace numels::functions {

/// Runs `work` on rank 0 of `comm` only; collective.
void onMaster(const parallel::Communicator& comm, const std::function<void()>& work);

}  // namespace numels::functions
