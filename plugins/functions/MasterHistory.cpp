#include "MasterHistory.hpp"

#include "OnMaster.hpp"

#include <stdexcept>

namespace numels::functions {

MasterHistory::MasterHistory(const parallel::Communicator& comm, const std::filesystem::path& file,
                             const std::vector<std::string>& columns, std::optional<double> resumeAfter)
    : comm_(comm), nColumns_(columns.size()) {
    onMaster(comm_, [&] { history_ = std::make_unique<io::CsvHistory>(file, columns, resumeAfter); });
}

void MasterHistory::row(const std::vector<double>& values) {
    if (history_) {
        history_->row(values);
        return;
    }
    // A wrong count is a bug: the other ranks find it as rank 0's file does.
    if (values.size() != nColumns_)
        throw std::logic_error("a history row of " + std::to_string(values.size()) + " values for " +
                               std::to_string(nColumns_) + " columns");
}

}  // namespace numels::functions
