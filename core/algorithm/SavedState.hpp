#pragma once
// The state a time step changes, as named arrays: every field, the face
// flux, the old-time levels a mode carries from one step to the next. Each
// part of a solver mode adds its arrays once, by name; then
//   capture()  copies them aside (the start of a step),
//   restore()  puts them back (a step that failed, an outer-corrector reset),
//   write/read make a checkpoint of them (Checkpoint.hpp).
// The arrays stay owned by their parts; this object only keeps views and the
// copies, sized once, so capturing a step allocates nothing.
#include "Export.hpp"
#include "Types.hpp"

#include <iosfwd>
#include <span>
#include <string>
#include <vector>

namespace numels::algorithm {

class NUMELS_API SavedState {
public:
    /// A view of `values` under `name` (unique); the array must outlive this object
    /// and keep its size. An array that no step changes (an initial field kept
    /// for comparison) is `fixed`: checkpointed, but not captured every step.
    enum class Kind { changesEveryStep, fixed };
    void add(std::string name, std::span<double> values, Kind kind = Kind::changesEveryStep);
    void add(std::string name, std::span<Vec3> values, Kind kind = Kind::changesEveryStep);
    /// An oriented value per face (a flux): a distributed checkpoint turns its
    /// sign where a rank's face points against the whole mesh's.
    void addFaceFlux(std::string name, std::span<double> values);
    /// Values that are the same on every rank (a body's state): a distributed
    /// checkpoint writes rank 0's and gives every rank the values it read.
    void addReplicated(std::string name, std::span<double> values);

    /// Copies every array aside.
    void capture();
    /// Puts the last captured copy back.
    void restore();

    /// Name, length and raw values of every array, in the order added.
    void write(std::ostream& out) const;
    /// Reads what write() wrote into the arrays; the names and lengths must match
    /// (`source` names the file in the error).
    void read(std::istream& in, const std::string& source);

    std::vector<std::string> names() const;

    /// An array as a checkpoint sees it: per cell (`components` values a
    /// cell) or, for a flux, per face.
    struct Array {
        std::string name;
        std::span<double> values;
        int components;
        bool faceFlux;
        bool replicated;
    };
    std::vector<Array> arrays() const;

    /// The checkpoint layout of named arrays (write() and read() use it, and
    /// so does a distributed checkpoint with whole-mesh arrays).
    static void writeArrays(std::ostream& out, const std::vector<std::pair<std::string, std::span<const double>>>& arrays);
    static void readArrays(std::istream& in, const std::vector<std::pair<std::string, std::span<double>>>& arrays,
                           const std::string& source);

private:
    struct Entry {
        std::string name;
        std::span<double> values;
        std::vector<double> copy;  ///< empty for a fixed array
        int components = 1;
        bool faceFlux = false;
        bool replicated = false;
    };
    void addEntry(Entry entry, Kind kind);
    std::vector<Entry> entries_;
};

}  // namespace numels::algorithm
