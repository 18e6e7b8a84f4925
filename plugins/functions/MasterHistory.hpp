#pragma once
// A function object's output/history/<name>.csv (io/CsvHistory.hpp) on a
// distributed run: the file is rank 0's alone. Every rank makes it and
// writes each row alike (both collective), and a failure to open it (a
// resumed file whose columns differ from the run's) stops every rank with
// rank 0's message. On one process it is the CsvHistory itself.
//   history_ = std::make_unique<MasterHistory>(mesh.communicator(), file, columns, resumeAfter);
//   history_->row(row);                              // rank 0's values are written
#include "io/CsvHistory.hpp"
#include "parallel/Communicator.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace numels::functions {

class MasterHistory {
public:
    MasterHistory(const parallel::Communicator& comm, const std::filesystem::path& file,
                  const std::vector<std::string>& columns, std::optional<double> resumeAfter);
    /// One row of exactly as many values as columns, written by rank 0.
    void row(const std::vector<double>& values);

private:
    const parallel::Communicator& comm_;
    std::size_t nColumns_;
    std::unique_ptr<io::CsvHistory> history_;  ///< rank 0 only
};

}  // namespace numels::functions
