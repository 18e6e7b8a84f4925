#include "TestFolder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <stdexcept>

namespace numels::verification {

namespace {

std::filesystem::path freshTempFolder(const std::filesystem::path& parent, const std::string& prefix) {
    std::filesystem::create_directories(parent);
    std::string pattern = (parent / (prefix + "-XXXXXX")).string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a folder " + pattern);
    return pattern;
}

}  // namespace

std::filesystem::path testFolder() {
    const std::filesystem::path root = NUMELS_TEST_TMP_DIR;
    const testing::TestInfo* test = testing::UnitTest::GetInstance()->current_test_info();
    if (!test) {
        static const std::filesystem::path outside = freshTempFolder(root, "run");
        return outside;
    }
    // Parameterised tests have '/' in their names.
    std::string name = std::string(test->test_suite_name()) + "." + test->name();
    std::replace(name.begin(), name.end(), '/', '_');
    const std::filesystem::path dir = root / name;
    static std::set<std::string> emptied;
    if (emptied.insert(name).second) std::filesystem::remove_all(dir);  // left by an earlier run of this test
    std::filesystem::create_directories(dir);
    return dir;
}

std::filesystem::path runFolder(const std::string& caseName) {
    static int runs = 0;
    const std::filesystem::path dir = testFolder() / (caseName + "-" + std::to_string(++runs));
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace numels::verification
