#pragma once
// Whole-mesh arrays of a distributed run's fields on rank 0, for what is
// written once for the whole mesh (VTK output, checkpoints, function objects
// that sample anywhere), and the way back for a restart. Cells come from
// their owners; a face from the rank that owns its global owner cell, turned
// to the global orientation (an oriented value, a flux, changes sign). The
// index lists are gathered once, at construction (collective). On a mesh
// without a partition the arrays are copies.
//   parallel::FieldGather gather(mesh);
//   const auto U = gather.cells(localU, 3);        // rank 0: nGlobalCells * 3 values
//   gather.scatterCells(U, localU, 3);             // every rank: its cells, ghosts too
#include "Export.hpp"
#include "Types.hpp"

#include <span>
#include <vector>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::parallel {

class Communicator;
struct MeshPartition;

class NUMELS_API FieldGather {
public:
    explicit FieldGather(const mesh::PolyMesh& mesh);

    /// False on a whole mesh (the arrays are plain copies).
    bool distributed() const { return partition_ != nullptr; }
    const Communicator& communicator() const { return *communicator_; }

    /// Every owned cell's `components` values, in global cell order, on rank 0 (empty elsewhere).
    std::vector<double> cells(std::span<const double> local, int components = 1) const;
    /// Every face's value in global face order on rank 0; `oriented` values
    /// (fluxes) change sign where the local face is turned over.
    std::vector<double> faces(std::span<const double> local, bool oriented) const;
    /// The local cells' values (ghosts too) from rank 0's whole-mesh array.
    void scatterCells(std::span<const double> global, std::span<double> local, int components = 1) const;
    /// The local faces' values (halo faces untouched) from rank 0's whole-mesh array.
    void scatterFaces(std::span<const double> global, std::span<double> local, bool oriented) const;

private:
    std::vector<double> assemble(const std::vector<double>& sent, const std::vector<Index>& order,
                                 std::size_t size, int components) const;

    const MeshPartition* partition_ = nullptr;
    const Communicator* communicator_ = nullptr;
    Index nCells_ = 0, nFaces_ = 0;
    std::vector<Index> faces_;              ///< local faces this rank gives (their global owner is here)
    std::vector<Index> cellOrder_, faceOrder_;  ///< rank 0: global index of each gathered value
};

}  // namespace numels::parallel
