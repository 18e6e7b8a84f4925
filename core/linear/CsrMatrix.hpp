#pragma once
// A square sparse matrix in compressed sparse row (CSR) form whose pattern is
// the mesh's face list: row c holds the diagonal and one entry per internal
// face of c (the neighbour in the owner's row, the owner in the neighbour's
// row), columns sorted within a row. The pattern and the face-to-slot maps
// are built once (DESIGN.md §8); fill() copies an LDU equation
// (fvm/LduSystem.hpp) into it in place with no allocation:
//     values[diagSlot[c]]  = diag[c]
//     values[upperSlot[f]] = upper[f]   (row owner[f], column neighbour[f])
//     values[lowerSlot[f]] = lower[f]   (row neighbour[f], column owner[f])
// Two faces between the same pair of cells share a slot and add up.
// patternId() and valuesId() change when the pattern or the values change, so
// solvers know when a symbolic analysis or a factorisation can be reused;
// both come from one process-wide counter and never repeat.
//
// On a distributed run's local mesh (parallel/MeshPartition.hpp) the rows of
// the owned cells come first and are the equation; the ghost rows are left
// as assembled and not used: multiply(), residual() and normFactor() work on
// the owned rows, with columns of ghosts read from x (current after a halo
// exchange), and normFactor() sums over every rank.
//
//   linear::CsrMatrix A(mesh);      // once
//   A.fill(pEqn);                   // every time step
//   solver->solve(A, pEqn.source, p);
#include "Export.hpp"
#include "Types.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace numels::fvm {
struct LduSystem;
}
namespace numels::mesh {
class PolyMesh;
}
namespace numels::parallel {
class Communicator;
struct MeshPartition;
}

namespace numels::linear {

class NUMELS_API CsrMatrix {
public:
    CsrMatrix() = default;
    /// The pattern of a mesh: rows = cells; all values zero.
    explicit CsrMatrix(const mesh::PolyMesh& mesh);

    /// (Re)build the pattern from a mesh; a new patternId().
    void build(const mesh::PolyMesh& mesh);
    /// (Re)build from internal-face addressing (owner[f] != neighbour[f]), all
    /// rows owned; throws std::invalid_argument on an out-of-range or
    /// self-connected face.
    void build(Index nCells, std::span<const Index> owner, std::span<const Index> neighbour);

    /// Copy the coefficients of an LDU equation (sizes must match the pattern:
    /// std::invalid_argument otherwise); a new valuesId(). No allocation.
    void fill(const fvm::LduSystem& eq);

    Index nRows() const { return nRows_; }
    /// Rows of the cells this process owns (nRows() without a partition).
    Index nOwnedRows() const { return nOwnedRows_; }
    /// The mesh of build(mesh) (nullptr after the face-list build), its
    /// partition (nullptr for a whole mesh) and its communicator.
    const mesh::PolyMesh* mesh() const { return mesh_; }
    const parallel::MeshPartition* partition() const;
    const parallel::Communicator& communicator() const;
    Index nNonZeros() const { return static_cast<Index>(columns_.size()); }
    Index nFaces() const { return static_cast<Index>(upperSlot_.size()); }

    /// Row r's entries are [rowStart[r], rowStart[r + 1]).
    std::span<const Index> rowStart() const { return rowStart_; }
    std::span<const Index> columns() const { return columns_; }
    std::span<const double> values() const { return values_; }
    /// Writable values; gives a new valuesId() (call again after each change).
    std::span<double> editValues();

    std::span<const Index> diagSlot() const { return diagSlot_; }
    std::span<const Index> upperSlot() const { return upperSlot_; }
    std::span<const Index> lowerSlot() const { return lowerSlot_; }

    /// Changes whenever the pattern is rebuilt (0: no pattern yet).
    std::uint64_t patternId() const { return patternId_; }
    /// Changes whenever the values may have changed.
    std::uint64_t valuesId() const { return valuesId_; }

    /// y = A x on the owned rows.
    void multiply(std::span<const double> x, std::span<double> y) const;
    /// r = b - A x on the owned rows.
    void residual(std::span<const double> b, std::span<const double> x, std::span<double> r) const;
    /// OpenFOAM's residual normalisation (lduMatrix::normFactor):
    ///   sum_c (|Ax_c - (A xRef)_c| + |b_c - (A xRef)_c|) + 1e-20,
    /// with xRef the uniform field of the average of x; Ax is A x. Sums and
    /// the average over the owned cells of every rank.
    double normFactor(std::span<const double> b, std::span<const double> x, std::span<const double> Ax) const;
    /// Upper and lower coefficients of every face equal to a relative
    /// tolerance (structural symmetry holds by construction).
    bool symmetric(double relTol = 1e-12) const;

private:
    void checkSizes(std::span<const double> x, std::span<const double> y) const;

    Index nRows_ = 0;
    Index nOwnedRows_ = 0;
    const mesh::PolyMesh* mesh_ = nullptr;
    std::vector<Index> rowStart_{0};
    std::vector<Index> columns_;
    std::vector<double> previous_;  ///< the values of the fill before, to tell whether they changed
    std::vector<double> values_;
    std::vector<Index> diagSlot_;
    std::vector<Index> upperSlot_;
    std::vector<Index> lowerSlot_;
    std::uint64_t patternId_ = 0;
    std::uint64_t valuesId_ = 0;
};

}  // namespace numels::linear
