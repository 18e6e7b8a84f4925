#pragma once
// A boundary patch: a named, typed, contiguous range of boundary faces.
#include "Export.hpp"
#include "Types.hpp"

#include <string>
#include <vector>

namespace numels::mesh {

/// Geometric patch types. `empty` (the front and back of a 2-D case) and
/// `symmetry` set the condition of every field on them; `halo` is the outer
/// side of a distributed run's ghost cells (parallel/MeshPartition.hpp), made
/// by numels, never by a user: zero gradient for every field.
enum class PatchType { patch, wall, empty, symmetry, halo };

NUMELS_API std::string toString(PatchType type);
/// Parse "patch", "wall", "empty", "symmetry" (OpenFOAM's "symmetryPlane" too);
/// throws InputError naming `where`.
NUMELS_API PatchType parsePatchType(const std::string& name, const std::string& where);

struct Patch {
    std::string name;
    PatchType type = PatchType::patch;
    Index start = 0;  ///< first face
    Index size = 0;   ///< number of faces
};

}  // namespace numels::mesh
