#pragma once
// The polyhedral, face-addressed mesh (OpenFOAM's polyMesh layout): points,
// faces as point lists, owner and neighbour per face, and boundary patches as
// contiguous face ranges. Internal faces come first, ordered upper-
// triangular (owner < neighbour, sorted by owner then neighbour); a face's
// points run counter-clockwise seen from the neighbour, so its area vector
// points from owner to neighbour, and out of the domain on the boundary.
// Topology is checked at construction; geometry (MeshGeometry) is computed once.
// Faces that close a periodic direction are internal faces whose neighbour
// lies one period away (CyclicFaces).
#include "Export.hpp"
#include "Types.hpp"
#include "mesh/CompactList.hpp"
#include "mesh/CyclicFaces.hpp"
#include "mesh/MeshGeometry.hpp"
#include "mesh/Patch.hpp"
#include "parallel/MeshPartition.hpp"

#include <memory>

#include <string>
#include <vector>

namespace numels::mesh {

class NUMELS_API PolyMesh {
public:
    /// Checks sizes, index ranges, face ordering and patch ranges; throws
    /// InputError naming the offending face, cell or point.
    PolyMesh(std::vector<Vec3> points, CompactList faces, std::vector<Index> owner, std::vector<Index> neighbour,
             std::vector<Patch> patches, CyclicFaces cyclic = {});

    Index nPoints() const { return static_cast<Index>(points_.size()); }
    Index nFaces() const { return faces_.size(); }
    Index nInternalFaces() const { return static_cast<Index>(neighbour_.size()); }
    Index nCells() const { return nCells_; }

    const std::vector<Vec3>& points() const { return points_; }
    const CompactList& faces() const { return faces_; }
    const std::vector<Index>& owner() const { return owner_; }
    const std::vector<Index>& neighbour() const { return neighbour_; }
    const std::vector<Patch>& patches() const { return patches_; }
    /// Faces of each cell (CSR), in increasing face order.
    const CompactList& cellFaces() const { return cellFaces_; }
    /// Index of the patch of a name, or -1.
    Index findPatch(const std::string& name) const;
    /// Patch index of a boundary face.
    Index patchOfFace(Index face) const;
    std::vector<std::string> patchNames() const;

    const MeshGeometry& geometry() const { return geometry_; }

    /// The faces joining cyclic pairs of patches (empty without mesh.cyclic).
    const CyclicFaces& cyclic() const { return cyclic_; }
    /// Position of a face in cyclic().faces, or -1 for an ordinary face.
    Index cyclicIndex(Index face) const;
    /// The points of a face as `cell` sees it (owner-to-neighbour orientation):
    /// faces()[face], except on the neighbour's side of a cyclic face.
    std::span<const Index> facePoints(Index face, Index cell) const;
    /// The centre of a face as `cell` sees it (moved by the shift on the
    /// neighbour's side of a cyclic face).
    Vec3 faceCentre(Index face, Index cell) const;

    /// A 2-D mesh: one cell thick with `empty` patches front and back.
    bool isTwoDimensional() const;

    /// A distributed run's local mesh: its cells, ghosts and neighbours
    /// (parallel/LocalMesh.hpp). nullptr for a whole mesh.
    const parallel::MeshPartition* partition() const { return partition_.get(); }
    void setPartition(std::shared_ptr<const parallel::MeshPartition> partition);
    /// Cells this process owns and solves for: the first nOwnedCells(), the
    /// rest are ghosts (all of them without a partition).
    Index nOwnedCells() const { return partition_ ? partition_->nOwnedCells : nCells_; }
    /// The communicator every reduction over this mesh goes through.
    const parallel::Communicator& communicator() const;

private:
    void checkTopology() const;
    void buildCellFaces();

    std::vector<Vec3> points_;
    CompactList faces_;
    std::vector<Index> owner_;
    std::vector<Index> neighbour_;
    std::vector<Patch> patches_;
    Index nCells_ = 0;
    CompactList cellFaces_;
    CyclicFaces cyclic_;
    std::vector<Index> boundaryPatch_;  ///< patch of each boundary face
    MeshGeometry geometry_;
    std::shared_ptr<const parallel::MeshPartition> partition_;
};

}  // namespace numels::mesh
