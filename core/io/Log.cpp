#include "io/Log.hpp"

#include "InputError.hpp"

#include <iostream>

namespace numels::io {

void Log::open(const std::filesystem::path& file, bool append) {
    std::filesystem::create_directories(file.parent_path());
    file_.open(file, append ? std::ios::app : std::ios::trunc);
    if (!file_) throw InputError(file.string() + ": cannot write the log file");
}

void Log::info(const std::string& line) {
    if (!quiet_) std::cout << line << '\n' << std::flush;
    if (file_) file_ << line << '\n' << std::flush;
}

void Log::record(const std::string& line) {
    if (file_) file_ << line << '\n' << std::flush;
}

}  // namespace numels::io
