#pragma once
// One CSV file of per-step values under output/history/, with a header row
// that carries SI units ("t [s]"). Each row is flushed as it is written, so a
// run that is killed keeps every whole row it wrote.
//
// A restarted run resumes the file: the rows up to the restart time (first
// column) are kept, later ones (written after the checkpoint by the run that
// stopped) are dropped, and new rows are appended.
#include "Export.hpp"

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace numels::io {

class NUMELS_API CsvHistory {
public:
    /// A new file, or, with `resumeAfter`, the existing one cut after that time.
    CsvHistory(const std::filesystem::path& file, const std::vector<std::string>& columns,
               std::optional<double> resumeAfter = std::nullopt);
    /// One row of exactly as many values as columns (anything else is a bug: logic_error).
    void row(const std::vector<double>& values);

private:
    void resume(const std::string& header, double after);

    std::filesystem::path file_;
    std::ofstream out_;
    std::size_t nColumns_;
};

}  // namespace numels::io
