// A seeded fuzz of case.json: mutants of tests/errors/base/case.json (deleted,
// inserted and replaced characters, odd numbers, odd values, comments,
// truncation) read as a case and walked with every typed read. Each must be
// accepted or rejected with an InputError; any other exception fails.
#include "algorithm/Case.hpp"
#include "dictionary/Dict.hpp"
#include "Types.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>

namespace numels {
namespace {

namespace fs = std::filesystem;

std::string mutate(std::string text, std::mt19937& rng) {
    auto pick = [&](std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
    static const std::vector<std::string> values = {
        "1e999", "-1e999", "1e-400", "99999999999999999999", "-0", "0.5", "-1", "null", "true", "[]", "{}", "\"\"",
        "[1,2]", "[1e308,1e308,1e308]", "\"x\"", "[[[[[[[[[[0]]]]]]]]]]", "{\"type\":\"x\"}", "//", "/*", "*/", "\"\\u0000\""};
    const std::size_t at = pick(text.size() + 1);
    switch (pick(7)) {
    case 0: return text.erase(std::min(at, text.size()), 1 + pick(8));
    case 1: return text.insert(at, std::string(1, "{}[]\",:0123456789.-eE/*\\ tfn"[pick(29)]));
    case 2: return text.substr(0, at);
    case 3: return text.insert(at, values[pick(values.size())]);
    default: {
        // Replace a value after a colon or a comma.
        std::size_t from = text.find_first_of(":,[", at);
        if (from == std::string::npos) return text;
        ++from;
        const std::size_t to = text.find_first_of(",}]", from);
        if (to == std::string::npos) return text;
        return text.replace(from, to - from, values[pick(values.size())]);
    }
    }
}

// Every typed read on every node: each gives a value or an InputError.
void walk(const Dict& d, int depth = 0) {
    auto tryRead = [](auto&& read) {
        try {
            read();
        } catch (const InputError&) {
        }
    };
    tryRead([&] { d.as<double>(); });
    tryRead([&] { d.as<std::string>(); });
    tryRead([&] { d.as<Vec3>(); });
    for (const auto& key : d.keys()) {
        tryRead([&] { d.get<double>(key); });
        tryRead([&] { d.get<int>(key); });
        tryRead([&] { d.get<long>(key); });
        tryRead([&] { d.get<bool>(key); });
        tryRead([&] { d.get<std::array<int, 3>>(key); });
        tryRead([&] { d.get<std::vector<double>>(key); });
        tryRead([&] { d.get<std::vector<int>>(key); });
        tryRead([&] { d.get<std::vector<std::string>>(key); });
        tryRead([&] { d.getOr<double>(key, 1.0); });
        tryRead([&] { d.list(key); });
        if (depth < 8) walk(d.sub(key), depth + 1);
    }
    if (d.isArray())
        for (std::size_t i = 0; i < d.size() && depth < 8; ++i) walk(d.at(i), depth + 1);
}

TEST(CaseJsonFuzz, MutantsAreAcceptedOrRejectedWithAnInputError) {
    const fs::path base = fs::path(NUMELS_SOURCE_DIR) / "tests/errors/base/case.json";
    std::ifstream in(base);
    const std::string original{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const fs::path dir = fs::temp_directory_path() / ("numels_CaseJsonFuzz_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::mt19937 rng(7);
    int accepted = 0, rejected = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int m = 0; m < 400; ++m) {
        std::string text = original;
        for (std::size_t k = 0, n = 1 + rng() % 3; k < n; ++k) text = mutate(text, rng);
        std::ofstream(dir / "case.json", std::ios::trunc) << text;
        SCOPED_TRACE("mutant " + std::to_string(m) + ":\n" + text);
        try {
            registry::PluginLoader loader;
            std::vector<std::string> overrides;  // every other mutant also takes two --set
            if (m % 2) overrides = {"time.endTime=0.2", "mesh.blocks[0].cells=[2,2,1]"};
            const algorithm::Case c(dir, overrides, loader);
            walk(c.dict());
            ++accepted;
        } catch (const InputError& e) {
            EXPECT_FALSE(std::string(e.what()).empty());
            ++rejected;
        } catch (const std::exception& e) {
            ADD_FAILURE() << "not an InputError: " << e.what();
        }
    }
    fs::remove_all(dir);
    RecordProperty("accepted", accepted);
    RecordProperty("rejected", rejected);
    RecordProperty("seconds", std::to_string(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()));
    EXPECT_GT(accepted, 20);
    EXPECT_GT(rejected, 100);
}

}  // namespace
}  // namespace numels
