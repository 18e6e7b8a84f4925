#pragma once
// Copies owned cells' values into the ghost cells that other ranks hold of
// them (parallel/MeshPartition.hpp): call it after a cell field changes by
// anything but a pointwise formula (a solve, a sum over faces). On a mesh
// without a partition it does nothing. Buffers are sized once.
//   parallel::HaloExchange halo(mesh);
//   solver->solve(A, b, p);  halo.update(p);
#include "Export.hpp"
#include "Types.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/MeshPartition.hpp"

#include <span>
#include <vector>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::parallel {

class NUMELS_API HaloExchange {
public:
    explicit HaloExchange(const mesh::PolyMesh& mesh);

    /// Ghost values from their owners; `values` has one entry per local cell.
    void update(std::span<double> values);
    void update(std::span<Vec3> values);
    /// False on a whole mesh: update() would do nothing.
    bool active() const { return partition_ != nullptr; }

private:
    template <int N> void exchange(double* values);

    const MeshPartition* partition_ = nullptr;
    const Communicator* communicator_ = nullptr;
    Index nCells_ = 0;
    std::vector<double> send_, receive_;
    std::vector<Transfer> transfers_;
};

}  // namespace numels::parallel
