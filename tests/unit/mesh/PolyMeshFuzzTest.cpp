// A seeded fuzz of the polyMesh reader: mutants of the fixtures (truncated
// files, wrong counts, out-of-range and negative labels, NaN/inf/garbage in
// points, deleted, duplicated and swapped lines, binary noise), each in its
// own folder. Each must be read or rejected with an InputError that says
// something, quickly and without exhausting memory; anything else (another
// exception, std::bad_alloc, a crash) fails the test.
#include "MeshTestSupport.hpp"

#include "OpenFoamMesh.hpp"

#include <sys/resource.h>

#include <cctype>
#include <chrono>
#include <random>

namespace numels::mesh::test {
namespace {

class Mutator {
public:
    explicit Mutator(unsigned seed) : rng_(seed) {}

    /// Spoils `text` one way; says how in `what`.
    std::string mutate(std::string text, bool binary, std::string& what) {
        switch (pick(binary ? 8 : 10)) {
        case 0: {
            const std::size_t at = pick(text.size());
            what = "truncated at byte " + std::to_string(at);
            return text.substr(0, at);
        }
        case 1: return replaceLine(text, {"999999999", "0", "-1", "-999999999", "2147483647", "4294967296"}, what);
        case 2: {
            const auto lines = splitLines(text);
            const std::size_t i = pick(lines.size());
            what = "line " + std::to_string(i) + " deleted";
            return joinLines(lines, i, 0);
        }
        case 3: {
            const auto lines = splitLines(text);
            const std::size_t i = pick(lines.size());
            what = "line " + std::to_string(i) + " duplicated";
            return joinLines(lines, i, 2);
        }
        case 4: {
            std::string noise;
            const std::size_t n = 1 + pick(16);
            for (std::size_t k = 0; k < n; ++k) noise += static_cast<char>(pick(256));
            const std::size_t at = pick(text.size());
            what = std::to_string(n) + " noise bytes at byte " + std::to_string(at);
            if (pick(2)) return text.insert(at, noise);
            return text.replace(at, std::min(n, text.size() - at), noise);
        }
        case 5: {
            const std::size_t at = pick(text.size());
            what = "byte " + std::to_string(at) + " flipped";
            if (!text.empty()) text[at] = static_cast<char>(text[at] ^ (1 << pick(8)));
            return text;
        }
        case 6: {
            auto lines = splitLines(text);
            const std::size_t i = pick(lines.size()), j = pick(lines.size());
            if (!lines.empty()) std::swap(lines[i], lines[j]);
            what = "lines " + std::to_string(i) + " and " + std::to_string(j) + " swapped";
            return joinLines(lines, lines.size(), 1);
        }
        case 7: return replaceToken(text, {"999999999", "-1", "-999999999", "2147483648", "99999999999999999999"}, what);
        case 8: return replaceToken(text, {"nan", "inf", "-inf", "1e400", "abc", "0x1p3", "1.5", "(", ")", ""}, what);
        default: return replaceToken(text, {"0", "1", "2268", "4746", "9176", "4432", "3", "14", "15"}, what);
        }
    }

private:
    std::size_t pick(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }

    static std::vector<std::string> splitLines(const std::string& text) {
        std::vector<std::string> lines;
        std::size_t start = 0;
        while (start <= text.size()) {
            const std::size_t end = std::min(text.find('\n', start), text.size());
            lines.push_back(text.substr(start, end - start));
            start = end + 1;
        }
        return lines;
    }
    // Lines joined again, line `i` written `times` times (0: deleted, 2: duplicated).
    static std::string joinLines(const std::vector<std::string>& lines, std::size_t i, int times) {
        std::string out;
        for (std::size_t k = 0; k < lines.size(); ++k)
            for (int t = 0; t < (k == i ? times : 1); ++t) out += lines[k] + (k + 1 < lines.size() ? "\n" : "");
        return out;
    }
    // A whole line that is a bare number (a list size or a label) replaced.
    std::string replaceLine(const std::string& text, const std::vector<std::string>& values, std::string& what) {
        auto lines = splitLines(text);
        std::vector<std::size_t> numeric;
        for (std::size_t k = 0; k < lines.size(); ++k)
            if (!lines[k].empty() && lines[k].find_first_not_of("0123456789") == std::string::npos) numeric.push_back(k);
        if (numeric.empty()) return replaceToken(text, values, what);
        const std::size_t k = numeric[pick(numeric.size())];
        const std::string& v = values[pick(values.size())];
        what = "line " + std::to_string(k) + " \"" + lines[k] + "\" -> " + v;
        lines[k] = v;
        return joinLines(lines, lines.size(), 1);
    }
    // A number token (digits, signs, points, exponents between delimiters) replaced.
    std::string replaceToken(std::string text, const std::vector<std::string>& values, std::string& what) {
        auto isNumberChar = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == 'e'; };
        for (int attempt = 0; attempt < 20; ++attempt) {
            std::size_t at = pick(text.size());
            if (at >= text.size() || !std::isdigit(static_cast<unsigned char>(text[at]))) continue;
            while (at > 0 && isNumberChar(text[at - 1])) --at;
            std::size_t end = at;
            while (end < text.size() && isNumberChar(text[end])) ++end;
            const std::string& v = values[pick(values.size())];
            what = "token \"" + text.substr(at, end - at) + "\" at byte " + std::to_string(at) + " -> \"" + v + "\"";
            return text.replace(at, end - at, v);
        }
        what = "unchanged";
        return text;
    }

    std::mt19937 rng_;
};

struct FuzzCounts {
    int accepted = 0, rejected = 0;
    double slowest = 0;
};

// `n` mutants of a fixture, one file spoilt in each.
void fuzz(const std::string& fixtureName, bool binary, int n, unsigned seed, FuzzCounts& counts) {
    TempDir tmp;
    Mutator mutator(seed);
    std::mt19937 choose(seed + 1);
    for (int m = 0; m < n; ++m) {
        const auto dir = copyPolyMesh(fixtureName, tmp.path() / std::to_string(m));
        const std::string file = polyMeshFiles[choose() % 5];
        std::string what;
        writeText(dir / file, mutator.mutate(readText(dir / file), binary && file != "boundary", what));
        SCOPED_TRACE(fixtureName + " mutant " + std::to_string(m) + ": " + file + ": " + what);

        const auto start = std::chrono::steady_clock::now();
        try {
            OpenFoamMesh::read(dir);
            ++counts.accepted;
        } catch (const InputError& e) {
            EXPECT_GT(std::string(e.what()).size(), dir.string().size() + 10) << e.what();
            ++counts.rejected;
        } catch (const std::bad_alloc&) {
            ADD_FAILURE() << "std::bad_alloc";
        } catch (const std::exception& e) {
            ADD_FAILURE() << "not an InputError: " << e.what();
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        EXPECT_LT(seconds, 2.0);
        counts.slowest = std::max(counts.slowest, seconds);
        std::filesystem::remove_all(dir.parent_path().parent_path());
    }
}

long maxResidentMegabytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024;
}

TEST(PolyMeshFuzz, MutantsAreReadOrRejectedQuicklyWithAMessage) {
    const auto start = std::chrono::steady_clock::now();
    FuzzCounts counts;
    fuzz("smallPolyMesh", false, 300, 1, counts);
    fuzz("smallPolyMeshBinary", true, 150, 2, counts);
    fuzz("damBreak", false, 60, 3, counts);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    RecordProperty("accepted", counts.accepted);
    RecordProperty("rejected", counts.rejected);
    RecordProperty("seconds", std::to_string(seconds));
    RecordProperty("slowestMutantSeconds", std::to_string(counts.slowest));
    RecordProperty("maxResidentMB", static_cast<int>(maxResidentMegabytes()));
    EXPECT_EQ(counts.accepted + counts.rejected, 510);
    EXPECT_GT(counts.rejected, 200);  // most mutants that change more than a comment are broken meshes
    EXPECT_LT(maxResidentMegabytes(), 1024);
}

}  // namespace
}  // namespace numels::mesh::test
