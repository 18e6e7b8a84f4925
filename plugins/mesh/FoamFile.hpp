#pragma once
// One file in OpenFOAM's FoamFile format, read for the `openfoam` mesh source:
// the FoamFile header (format ascii or binary, class, arch with the label and
// scalar sizes) and readers for what a constant/polyMesh holds: label lists,
// vector lists, faceList / faceCompactList, and the tokens of a dictionary
// (for the boundary file). Comments (// and /* */) are skipped. Errors are
// InputErrors naming the file and the line, e.g.
//   constant/polyMesh/faces:27: face 9 of 15: expected a point label, found ")"
// Nothing is sized from a count before the count is checked: a list may not
// claim more entries than the rest of the file can hold (or than its
// ListBounds allow), and labels are range-checked as they are read, so a
// corrupt file fails fast instead of allocating gigabytes.
//
//   FoamFile owner(dir / "owner");            // a missing file (or only owner.gz) is an error
//   std::vector<Index> own = owner.readLabelList("owner");
#include "Types.hpp"
#include "mesh/CompactList.hpp"

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace numels::mesh {

/// What a list must keep to, checked while it is read.
struct ListBounds {
    long long maxSize = -1;     ///< most entries; -1: as many as the file can hold
    std::string maxSizeReason;  ///< why, for messages ("faces holds 9176 faces")
    long long minLabel = 0;     ///< polyMesh labels are never negative
    long long maxLabel = std::numeric_limits<Index>::max();
    std::string labelMeaning = "label";  ///< "point label", "cell label"
    std::string maxLabelReason;          ///< why, for messages ("points holds 4746 points")
};

class FoamFile {
public:
    /// Reads the file and its header.
    explicit FoamFile(const std::filesystem::path& file);

    const std::filesystem::path& path() const { return path_; }
    /// The header's class ("labelList", "faceList", ...), "" if none.
    const std::string& className() const { return class_; }
    bool isBinary() const { return binary_; }
    /// The header's note ("nPoints:4746  nCells:2268 ..."), "" if none.
    const std::string& note() const { return note_; }
    /// A count in the note ("nCells" -> 2268), or -1.
    long long noteCount(const std::string& key) const;
    /// Fails unless the header's class is one of `expected` (no header: anything goes).
    void requireClass(const std::vector<std::string>& expected) const;

    /// `N ( a b ... )`, `N{a}` or `( a b ... )`; binary as the header says.
    std::vector<Index> readLabelList(const std::string& what, const ListBounds& bounds = {});
    /// `N ( (x y z) ... )`; every component finite.
    std::vector<Vec3> readVectorList(const std::string& what);
    /// The faces, as a faceList `N ( 4(a b c d) ... )` or a faceCompactList
    /// (offsets list, then point labels list), chosen by the header's class;
    /// point labels are checked against `nPoints`.
    CompactList readFaces(long long nPoints = std::numeric_limits<Index>::max());

    // Tokens, for dictionaries.
    /// Skips blanks and comments; the next character, or '\0' at the end.
    char peek();
    /// Consumes character `c` or fails ("expected `what`").
    void expect(char c, const std::string& what);
    /// A word or a quoted string.
    std::string readWord(const std::string& what);
    /// A label (integer).
    long long readLabel(const std::string& what);
    /// The size before a list, or -1 for a list without one; leaves the '(' or '{'.
    long long readListSize(const std::string& what);
    /// Skips the value of a dictionary entry: up to its ';', or a whole { ... } sub-dictionary.
    void skipEntryValue();
    int line() const { return line_; }
    /// The line of the size of the last list read (for errors about the list as a whole).
    int listLine() const { return listLine_; }

    /// Throws an InputError "file:line: message".
    [[noreturn]] void fail(const std::string& message) const;
    [[noreturn]] void failAt(int line, const std::string& message) const;
    /// Throws an InputError "file: message" (for an entry, where the line is not kept).
    [[noreturn]] void failFile(const std::string& message) const;
    /// A short quote of what comes next, for "found ..." in messages.
    std::string found();

private:
    void readHeader();
    void skipSpace();
    bool tryLabel(long long& v);
    bool tryScalar(double& v);
    template <class T> T readRaw(std::size_t bytes, const std::string& what);
    std::vector<Index> readRawLabels(std::size_t n, const std::string& what, const ListBounds& bounds);
    /// Fails unless `n` entries of at least `bytes` each fit in the rest of the file.
    void requireRoom(long long n, std::size_t bytes, const std::string& what, int line) const;
    /// Fails unless `v` is within the bounds (entry `i` of `what`).
    void checkLabel(long long v, const ListBounds& bounds, const std::string& what, long long i) const;

    std::filesystem::path path_;
    std::string text_;
    std::size_t pos_ = 0;
    int line_ = 1;
    int listLine_ = 1;
    int classLine_ = 1;
    std::string class_;
    std::string note_;
    bool binary_ = false;
    int labelBytes_ = 4, scalarBytes_ = 8;
};

}  // namespace numels::mesh
