#pragma once
// Where a verification run writes: a folder of the running test's own, so
// that tests run in parallel by ctest never share or wipe each other's output.
//     <build>/tests/tmp/<Suite>.<Test>/<case>-<n>     (n counts the runs of the test)
// Outside a test (the report programs) the folder is a fresh mkdtemp one.
#include <filesystem>
#include <string>

namespace numels::verification {

/// The running test's folder, emptied the first time this process asks for it.
std::filesystem::path testFolder();

/// A new, empty output folder for one run of caseName in the running test.
std::filesystem::path runFolder(const std::string& caseName);

}  // namespace numels::verification
