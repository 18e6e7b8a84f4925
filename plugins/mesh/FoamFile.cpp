#include "FoamFile.hpp"

#include "InputError.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace numels::mesh {

namespace {

bool isDelimiter(char c) {
    return std::isspace(static_cast<unsigned char>(c)) || c == '(' || c == ')' || c == '{' || c == '}' || c == ';' ||
           c == '[' || c == ']' || c == '"';
}

}  // namespace

FoamFile::FoamFile(const std::filesystem::path& file) : path_(file) {
    std::ifstream in(file, std::ios::binary);
    if (!in || std::filesystem::is_directory(file)) {
        std::filesystem::path gz = file;
        gz += ".gz";
        if (std::filesystem::exists(gz))
            throw InputError(gz.string() + ": gzip-compressed mesh files are not read; uncompress it (gunzip " +
                             gz.string() + "), or write the mesh with \"writeCompression off;\" in system/controlDict");
        throw InputError(file.string() + ": cannot open file (does it exist?)");
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text_ = buffer.str();
    readHeader();
}

void FoamFile::fail(const std::string& message) const { failAt(line_, message); }

void FoamFile::failAt(int line, const std::string& message) const {
    throw InputError(path_.string() + ":" + std::to_string(line) + ": " + message);
}

void FoamFile::failFile(const std::string& message) const { throw InputError(path_.string() + ": " + message); }

void FoamFile::skipSpace() {
    const std::size_t n = text_.size();
    while (pos_ < n) {
        const char c = text_[pos_];
        if (c == '\n') {
            ++line_;
            ++pos_;
        } else if (std::isspace(static_cast<unsigned char>(c))) {
            ++pos_;
        } else if (c == '/' && pos_ + 1 < n && text_[pos_ + 1] == '/') {
            while (pos_ < n && text_[pos_] != '\n') ++pos_;
        } else if (c == '/' && pos_ + 1 < n && text_[pos_ + 1] == '*') {
            const int start = line_;
            pos_ += 2;
            while (pos_ + 1 < n && !(text_[pos_] == '*' && text_[pos_ + 1] == '/')) {
                if (text_[pos_] == '\n') ++line_;
                ++pos_;
            }
            if (pos_ + 1 >= n) failAt(start, "unterminated /* comment");
            pos_ += 2;
        } else {
            break;
        }
    }
}

char FoamFile::peek() {
    skipSpace();
    return pos_ < text_.size() ? text_[pos_] : '\0';
}

std::string FoamFile::found() {
    const char c = peek();
    if (c == '\0') return "the end of the file";
    if (isDelimiter(c) && c != '"') return std::string("\"") + c + "\"";
    std::size_t e = pos_ + 1;
    while (e < text_.size() && e - pos_ < 24 && !isDelimiter(text_[e])) ++e;
    std::string token = text_.substr(pos_, e - pos_);
    for (char& ch : token)
        if (!std::isprint(static_cast<unsigned char>(ch))) ch = '?';
    return "\"" + token + "\"";
}

void FoamFile::expect(char c, const std::string& what) {
    if (peek() != c) fail("expected " + what + ", found " + found());
    ++pos_;
}

std::string FoamFile::readWord(const std::string& what) {
    const char c = peek();
    if (c == '"') {
        const int start = line_;
        const std::size_t e = text_.find('"', pos_ + 1);
        if (e == std::string::npos) failAt(start, "unterminated string");
        std::string s = text_.substr(pos_ + 1, e - pos_ - 1);
        for (char ch : s)
            if (ch == '\n') ++line_;
        pos_ = e + 1;
        return s;
    }
    if (c == '\0' || isDelimiter(c)) fail("expected " + what + ", found " + found());
    std::size_t e = pos_;
    while (e < text_.size() && !isDelimiter(text_[e])) ++e;
    std::string s = text_.substr(pos_, e - pos_);
    pos_ = e;
    return s;
}

bool FoamFile::tryLabel(long long& v) {
    skipSpace();
    const char* first = text_.data() + pos_;
    const char* last = text_.data() + text_.size();
    const auto [end, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || (end < last && !isDelimiter(*end))) return false;
    pos_ += static_cast<std::size_t>(end - first);
    return true;
}

bool FoamFile::tryScalar(double& v) {
    skipSpace();
    const char* first = text_.data() + pos_;
    const char* last = text_.data() + text_.size();
    const auto [end, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || (end < last && !isDelimiter(*end))) return false;
    pos_ += static_cast<std::size_t>(end - first);
    return true;
}

long long FoamFile::readLabel(const std::string& what) {
    long long v = 0;
    if (!tryLabel(v)) fail("expected " + what + ", found " + found());
    return v;
}

long long FoamFile::readListSize(const std::string& what) {
    listLine_ = (skipSpace(), line_);
    if (peek() == '(') return -1;
    const long long n = readLabel("the size of " + what);
    if (n < 0) fail("expected the size of " + what + ", found " + std::to_string(n));
    const char c = peek();
    if (c != '(' && c != '{') fail("expected \"(\" after the size of " + what + ", found " + found());
    return n;
}

void FoamFile::skipEntryValue() {
    const int start = line_;
    if (peek() == '{') {
        int depth = 0;
        do {
            const char c = peek();
            if (c == '\0') failAt(start, "unterminated { sub-dictionary");
            if (c == '"') {
                readWord("");
                continue;
            }
            if (c == '{') ++depth;
            if (c == '}') --depth;
            ++pos_;
        } while (depth > 0);
        return;
    }
    int depth = 0;
    for (;;) {
        const char c = peek();
        if (c == '\0') failAt(start, "entry without a closing \";\"");
        if (c == '"') {
            readWord("");
            continue;
        }
        if (c == '(' || c == '{') ++depth;
        if (c == ')' || c == '}') {
            if (depth == 0) fail("expected \";\" to end the entry, found " + found());
            --depth;
        }
        ++pos_;
        if (c == ';' && depth == 0) return;
    }
}

void FoamFile::readHeader() {
    if (peek() == '\0') fail("empty file");
    const std::size_t start = pos_;
    const int startLine = line_;
    if (isDelimiter(peek()) || readWord("") != "FoamFile") {
        // No header: OpenFOAM's defaults, ascii.
        pos_ = start;
        line_ = startLine;
        return;
    }
    expect('{', "\"{\" after FoamFile");
    std::string format = "ascii", arch;
    int formatLine = line_, archLine = line_;
    while (peek() != '}') {
        if (peek() == '\0') failAt(startLine, "unterminated FoamFile header");
        const std::string key = readWord("a header keyword");
        const int keyLine = line_;
        std::string value;
        while (peek() != ';') {
            if (peek() == '\0' || peek() == '}') fail("expected \";\" after header entry \"" + key + "\"");
            if (!value.empty()) value += ' ';
            value += readWord("a value");
        }
        ++pos_;
        if (key == "format") {
            format = value;
            formatLine = keyLine;
        } else if (key == "class") {
            class_ = value;
            classLine_ = keyLine;
        } else if (key == "note") {
            note_ = value;
        } else if (key == "arch") {
            arch = value;
            archLine = keyLine;
        }
    }
    ++pos_;

    if (format == "binary")
        binary_ = true;
    else if (format != "ascii")
        failAt(formatLine, "expected format ascii or binary, found \"" + format + "\"");
    std::stringstream parts(arch);
    for (std::string part; std::getline(parts, part, ';');) {
        if (part == "MSB") failAt(archLine, "big-endian (MSB) files are not supported");
        if (part.rfind("label=", 0) == 0) labelBytes_ = std::atoi(part.c_str() + 6) / 8;
        if (part.rfind("scalar=", 0) == 0) scalarBytes_ = std::atoi(part.c_str() + 7) / 8;
    }
    if (labelBytes_ != 4 && labelBytes_ != 8)
        failAt(archLine, "expected label=32 or label=64 in arch \"" + arch + "\"");
    if (scalarBytes_ != 4 && scalarBytes_ != 8)
        failAt(archLine, "expected scalar=32 or scalar=64 in arch \"" + arch + "\"");
}

long long FoamFile::noteCount(const std::string& key) const {
    const std::string tag = key + ":";
    const auto at = note_.find(tag);
    if (at == std::string::npos) return -1;
    long long v = -1;
    const char* first = note_.data() + at + tag.size();
    const auto [end, ec] = std::from_chars(first, note_.data() + note_.size(), v);
    return ec == std::errc() && v >= 0 ? v : -1;
}

void FoamFile::requireRoom(long long n, std::size_t bytes, const std::string& what, int line) const {
    const std::size_t left = text_.size() - std::min(pos_, text_.size());
    if (n > 0 && static_cast<unsigned long long>(n) > left / bytes)
        failAt(line, what + " claims " + std::to_string(n) + " entries, but the " + std::to_string(left) +
                         " bytes left in the file hold at most " + std::to_string(left / bytes));
}

void FoamFile::checkLabel(long long v, const ListBounds& b, const std::string& what, long long i) const {
    if (v >= b.minLabel && v <= b.maxLabel) return;
    std::string range = v < b.minLabel ? (b.minLabel == 0 ? "a negative " + b.labelMeaning
                                                          : "below " + std::to_string(b.minLabel))
                                       : "out of range; the largest " + b.labelMeaning + " is " +
                                             std::to_string(b.maxLabel);
    if (v > b.maxLabel && !b.maxLabelReason.empty()) range += " (" + b.maxLabelReason + ")";
    fail("entry " + std::to_string(i) + " of " + what + " is " + std::to_string(v) + ", " + range);
}

void FoamFile::requireClass(const std::vector<std::string>& expected) const {
    if (class_.empty()) return;
    for (const auto& c : expected)
        if (c == class_) return;
    std::string list;
    for (const auto& c : expected) list += (list.empty() ? "" : " or ") + c;
    failAt(classLine_, "expected class " + list + ", found class \"" + class_ + "\"");
}

template <class T> T FoamFile::readRaw(std::size_t bytes, const std::string& what) {
    if (pos_ + bytes > text_.size()) fail("binary data of " + what + " ends early");
    T v{};
    std::memcpy(&v, text_.data() + pos_, bytes);
    pos_ += bytes;
    return v;
}

std::vector<Index> FoamFile::readRawLabels(std::size_t n, const std::string& what, const ListBounds& bounds) {
    requireRoom(static_cast<long long>(n), labelBytes_, "the binary data of " + what, line_);
    std::vector<Index> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const long long v = labelBytes_ == 4 ? readRaw<std::int32_t>(4, what) : readRaw<std::int64_t>(8, what);
        checkLabel(v, bounds, what, static_cast<long long>(i));
        out[i] = static_cast<Index>(v);
    }
    return out;
}

std::vector<Index> FoamFile::readLabelList(const std::string& what, const ListBounds& bounds) {
    const long long n = readListSize(what);
    const int sizeLine = listLine_;
    if (n > bounds.maxSize && bounds.maxSize >= 0)
        failAt(sizeLine, what + " holds " + std::to_string(n) + " entries, but " + bounds.maxSizeReason);
    std::vector<Index> out;
    // The message is only built on failure: lists have millions of entries.
    auto label = [&](std::size_t i) {
        long long v = 0;
        if (!tryLabel(v))
            fail("expected a label (entry " + std::to_string(i) + " of " + what + "), found " + found());
        checkLabel(v, bounds, what, static_cast<long long>(i));
        return static_cast<Index>(v);
    };
    if (n < 0) {
        expect('(', "\"(\"");
        while (peek() != ')') {
            if (peek() == '\0') fail("list " + what + " is not closed by \")\"");
            out.push_back(label(out.size()));
            if (bounds.maxSize >= 0 && static_cast<long long>(out.size()) > bounds.maxSize)
                failAt(sizeLine, what + " holds more than " + std::to_string(bounds.maxSize) + " entries, but " +
                                     bounds.maxSizeReason);
        }
        ++pos_;
        return out;
    }
    if (peek() == '{') {
        // N{a}: no file size bounds N; without ListBounds, at most one entry a byte of the file.
        if (bounds.maxSize < 0 && static_cast<unsigned long long>(n) > text_.size())
            failAt(sizeLine, "the uniform list " + what + " claims " + std::to_string(n) + " entries, more than its " +
                                 std::to_string(text_.size()) + "-byte file can mean");
        ++pos_;
        out.assign(static_cast<std::size_t>(n), label(0));
        expect('}', "\"}\" after the value of a uniform list");
        return out;
    }
    ++pos_;
    if (binary_) {
        out = readRawLabels(static_cast<std::size_t>(n), what, bounds);
    } else {
        requireRoom(n, 2, what, sizeLine);  // a digit and a blank (or the closing ")") an entry
        out.reserve(static_cast<std::size_t>(n));
        for (long long i = 0; i < n; ++i) out.push_back(label(static_cast<std::size_t>(i)));
    }
    if (peek() != ')')
        fail("expected \")\" after the " + std::to_string(n) + " entries of " + what + ", found " + found());
    ++pos_;
    return out;
}

std::vector<Vec3> FoamFile::readVectorList(const std::string& what) {
    const long long n = readListSize(what);
    const int sizeLine = listLine_;
    if (n < 0) fail("expected the size of " + what + " before its \"(\"");
    std::vector<Vec3> out;
    auto finite = [&](const Vec3& x, long long i) {
        for (int d = 0; d < 3; ++d)
            if (!std::isfinite(x[d]))
                fail("entry " + std::to_string(i) + " of " + what + " has component " + std::to_string(d) + " = " +
                     std::to_string(x[d]) + "; expected a finite number");
        return x;
    };
    auto vector = [&](long long i) {
        auto entry = [&] { return "entry " + std::to_string(i) + " of " + what; };
        Vec3 x;
        if (peek() != '(') fail("expected \"(\" starting " + entry() + ", found " + found());
        ++pos_;
        for (int d = 0; d < 3; ++d)
            if (!tryScalar(x[d])) fail("expected a number (" + entry() + "), found " + found());
        if (peek() != ')') fail("expected \")\" after the 3 components of " + entry() + ", found " + found());
        ++pos_;
        return finite(x, i);
    };
    if (peek() == '{') {
        if (static_cast<unsigned long long>(n) > text_.size())
            failAt(sizeLine, "the uniform list " + what + " claims " + std::to_string(n) + " entries, more than its " +
                                 std::to_string(text_.size()) + "-byte file can mean");
        ++pos_;
        out.assign(static_cast<std::size_t>(n), vector(0));
        expect('}', "\"}\" after the value of a uniform list");
        return out;
    }
    ++pos_;
    requireRoom(n, binary_ ? 3 * static_cast<std::size_t>(scalarBytes_) : 7, what, sizeLine);  // "(0 0 0)"
    out.reserve(static_cast<std::size_t>(n));
    for (long long i = 0; i < n; ++i) {
        if (binary_) {
            Vec3 x;
            for (int d = 0; d < 3; ++d)
                x[d] = scalarBytes_ == 8 ? readRaw<double>(8, what) : double(readRaw<float>(4, what));
            out.push_back(finite(x, i));
        } else {
            out.push_back(vector(i));
        }
    }
    if (peek() != ')')
        fail("expected \")\" after the " + std::to_string(n) + " entries of " + what + ", found " + found());
    ++pos_;
    return out;
}

CompactList FoamFile::readFaces(long long nPoints) {
    ListBounds points;
    points.maxLabel = nPoints - 1;
    points.labelMeaning = "point label";
    points.maxLabelReason = "points holds " + std::to_string(nPoints) + " points";
    CompactList faces;
    if (class_ == "faceCompactList") {
        const int offsetLine = line_;
        ListBounds offsetBounds;
        offsetBounds.labelMeaning = "offset";
        const std::vector<Index> offsets = readLabelList("face offsets", offsetBounds);
        const std::vector<Index> items = readLabelList("face point labels", points);
        if (offsets.empty() || offsets.front() != 0)
            failAt(offsetLine, "face offsets must start with 0");
        if (offsets.back() != static_cast<Index>(items.size()))
            failAt(offsetLine, "the last face offset is " + std::to_string(offsets.back()) + ", but there are " +
                                   std::to_string(items.size()) + " point labels");
        faces.reserve(offsets.size() - 1, items.size());
        for (std::size_t f = 0; f + 1 < offsets.size(); ++f) {
            if (offsets[f + 1] < offsets[f] || offsets[f + 1] > offsets.back())
                failAt(offsetLine, "face offsets must rise from 0 to " + std::to_string(offsets.back()) +
                                       " (the number of point labels), but face " + std::to_string(f) +
                                       " runs from offset " + std::to_string(offsets[f]) + " to " +
                                       std::to_string(offsets[f + 1]));
            faces.append(std::span<const Index>(items.data() + offsets[f], offsets[f + 1] - offsets[f]));
        }
        return faces;
    }
    const long long n = readListSize("faces");
    if (n < 0) fail("expected the number of faces before \"(\"");
    expect('(', "\"(\"");
    requireRoom(n, 4, "faces", listLine_);  // "0()" and a blank
    faces.reserve(static_cast<std::size_t>(n), 4 * static_cast<std::size_t>(n));
    std::vector<Index> face;
    for (long long f = 0; f < n; ++f) {
        auto entry = [&] { return "face " + std::to_string(f) + " of " + std::to_string(n); };
        long long m = 0;
        if (!tryLabel(m) || m < 0) fail(entry() + ": expected its number of points, found " + found());
        if (peek() != '(') fail(entry() + ": expected \"(\" after its number of points, found " + found());
        ++pos_;
        if (binary_) {
            face = readRawLabels(static_cast<std::size_t>(m), entry(), points);
        } else {
            requireRoom(m, 2, entry(), line_);
            face.resize(static_cast<std::size_t>(m));
            for (long long p = 0; p < m; ++p) {
                long long v = 0;
                if (!tryLabel(v)) fail(entry() + ": expected a point label, found " + found());
                checkLabel(v, points, entry(), p);
                face[static_cast<std::size_t>(p)] = static_cast<Index>(v);
            }
        }
        if (peek() != ')')
            fail(entry() + ": expected \")\" after its " + std::to_string(m) + " point labels, found " + found());
        ++pos_;
        faces.append(face);
    }
    if (peek() != ')') fail("expected \")\" after the " + std::to_string(n) + " faces, found " + found());
    ++pos_;
    return faces;
}

}  // namespace numels::mesh
