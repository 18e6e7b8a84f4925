#pragma once
// What a run prints: to the terminal and to output/log.txt.
#include "Export.hpp"

#include <filesystem>
#include <fstream>
#include <string>

namespace numels::io {

class NUMELS_API Log {
public:
    /// Terminal only until open() gives the file.
    Log() = default;
    explicit Log(const std::filesystem::path& file) { open(file); }
    /// Writes to `file` from now on (appending keeps what a restarted run logged).
    void open(const std::filesystem::path& file, bool append = false);
    void info(const std::string& line);
    /// To the file only (what the terminal sees otherwise, e.g. main's error message).
    void record(const std::string& line);
    /// Don't echo to the terminal (tests); the file still gets everything.
    void setQuiet(bool quiet) { quiet_ = quiet; }

private:
    std::ofstream file_;
    bool quiet_ = false;
};

}  // namespace numels::io
