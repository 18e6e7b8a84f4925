#pragma once
// CASE/checkpoint/state.bin: the latest complete state of a run (DESIGN.md §7),
// from which `numels run CASE --restart` continues with the same results as a
// run that was never stopped. One file, written atomically (io::AtomicFile):
// a run killed while writing leaves the previous checkpoint whole.
//
// Layout: the line "numels checkpoint 1", a JSON header (model, mesh size,
// time control, output counters) as a length and text, then the arrays of a
// SavedState (names, lengths, raw doubles, native byte order).
#include "Export.hpp"
#include "algorithm/SavedState.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace numels::parallel {
class FieldGather;
}

namespace numels::algorithm {

struct CheckpointHeader {
    std::string model;
    long nCells = 0, nFaces = 0;
    nlohmann::json time;    ///< TimeControl::state()
    nlohmann::json output;  ///< the run's own counters (writes so far, ...)
};

/// Writes `dir`/state.bin atomically (creating `dir`). With a `gather` of a
/// distributed mesh the arrays are gathered to rank 0, which writes the file
/// a one-process run of the whole mesh would (collective): a run continues
/// on any number of ranks.
NUMELS_API void writeCheckpoint(const std::filesystem::path& dir, const CheckpointHeader& header,
                                const SavedState& state, const parallel::FieldGather* gather = nullptr);

/// Reads `dir`/state.bin into `state` and returns its header; a checkpoint of
/// another model or mesh, a missing or a truncated file is an InputError.
/// With a `gather`, rank 0 reads and every rank gets its part (collective;
/// an error is thrown on every rank). `nCells` and `nFaces` are the whole mesh's.
NUMELS_API CheckpointHeader readCheckpoint(const std::filesystem::path& dir, const std::string& model, long nCells,
                                           long nFaces, SavedState& state,
                                           const parallel::FieldGather* gather = nullptr);

}  // namespace numels::algorithm
