#pragma once
// openfoam: reads an OpenFOAM polyMesh folder (points, faces, owner,
// neighbour, boundary), ascii or binary (per the FoamFile header and its
// arch), faces as faceList or faceCompactList. Patch types patch, wall,
// empty, symmetryPlane and symmetry are understood; any other type is an
// error naming the patch. Compressed (.gz) files are not read.
//
//   "mesh": {"type": "openfoam", "path": "constant/polyMesh"}
//
// The path is relative to the case folder; a case folder given for it gets a
// "did you mean CASE/constant/polyMesh?". nCells = max(owner, neighbour) + 1,
// bounded by the owner header's note (nCells:N) or by nFaces / 2, and every
// cell needs at least 4 faces; counts and labels are checked before anything
// is sized from them (FoamFile).
#include "mesh/MeshSource.hpp"

#include <filesystem>

namespace numels::mesh {

class OpenFoamMesh : public MeshSource {
public:
    OpenFoamMesh(const MeshSourceContext& context, const Dict& dict);
    static ParamSpec parameters();
    std::unique_ptr<PolyMesh> build() const override;

    /// Reads the polyMesh folder `dir` (errors name the file and line).
    static std::unique_ptr<PolyMesh> read(const std::filesystem::path& dir);

private:
    std::filesystem::path dir_;
};

}  // namespace numels::mesh
