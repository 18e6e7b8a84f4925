#include "io/CsvHistory.hpp"

#include "InputError.hpp"
#include "io/AtomicFile.hpp"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <stdexcept>

namespace numels::io {

CsvHistory::CsvHistory(const std::filesystem::path& file, const std::vector<std::string>& columns,
                       std::optional<double> resumeAfter)
    : file_(file), nColumns_(columns.size()) {
    std::filesystem::create_directories(file.parent_path());
    std::string header;
    for (std::size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
    if (resumeAfter && std::filesystem::exists(file)) {
        resume(header, *resumeAfter);
        out_.open(file, std::ios::app);
    } else {
        out_.open(file, std::ios::trunc);
        if (out_) out_ << header << '\n';
    }
    if (!out_) throw RunError(file.string() + ": cannot write");
    out_ << std::setprecision(12);
    out_.flush();
}

// Rewrites the file (atomically) with the header and the rows up to `after`.
void CsvHistory::resume(const std::string& header, double after) {
    std::ifstream in(file_);
    std::string line;
    std::getline(in, line);
    if (line != header)
        throw InputError(file_.string() + ": its columns differ from this run's, so it cannot be continued\n"
                                          "  file: " + line + "\n  run:  " + header);
    // Rows are printed with 12 digits: a row at the restart time may read up to
    // 1e-12 relative above it.
    const double limit = after + 1e-10 * std::max(1.0, std::abs(after));
    AtomicFile out(file_);
    out.stream() << header << '\n';
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        char* end = nullptr;
        const double t = std::strtod(line.c_str(), &end);
        if (end == line.c_str() || t > limit) break;
        out.stream() << line << '\n';
    }
    in.close();
    out.commit();
}

void CsvHistory::row(const std::vector<double>& values) {
    if (values.size() != nColumns_)
        throw std::logic_error(file_.string() + ": a row of " + std::to_string(values.size()) + " values for " +
                               std::to_string(nColumns_) + " columns");
    for (std::size_t i = 0; i < values.size(); ++i) out_ << (i ? "," : "") << values[i];
    out_ << '\n';
    out_.flush();
}

}  // namespace numels::io
