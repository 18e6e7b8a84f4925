#pragma once
// Writes boundary patches as an ASCII STL surface (one "solid" a patch), for
// inspection and for other tools (a hull surface for snappyHexMesh, a CAD
// viewer): each face split into triangles about its centre, the normals out
// of the domain's boundary reversed, so they point out of a body the patch
// bounds (into the fluid), as STL's outward normals of a solid do.
//   io::writeStl(mesh, {mesh.findPatch("hull")}, "output/mesh/hull.stl");
#include "Export.hpp"
#include "Types.hpp"

#include <filesystem>
#include <vector>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::io {

/// Writes `file` atomically; RunError if it cannot be written.
NUMELS_API void writeStl(const mesh::PolyMesh& mesh, const std::vector<Index>& patches,
                         const std::filesystem::path& file);

}  // namespace numels::io
