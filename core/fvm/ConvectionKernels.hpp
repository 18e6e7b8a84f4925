#pragma once
// The face loops of scalar convection in donor/acceptor form (see
// FaceInterpolation.hpp): the net outflow of a cell, and the implicit upwind
// operator that the theta-method iterates with. Plain loops over faces, no
// virtual calls.
#include "Export.hpp"
#include "Types.hpp"

#include <span>
#include <vector>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::fvm {

/// div[c] = sum over the faces of c of F_f phi_f (outward), with
/// phi_f = phi_C + beta_f (phi_D - phi_C) inside and, on the boundary, the
/// cell value where the flux leaves and `inflowValues` where it enters.
NUMELS_API void convectiveDivergence(const mesh::PolyMesh& mesh, std::span<const double> flux,
                                     std::span<const double> phi, std::span<const double> beta,
                                     std::span<const double> inflowValues, std::span<double> div);

/// The same face values as convectiveDivergence, as face fluxes: faceFlux[f] = F_f phi_f.
NUMELS_API void convectiveFaceFlux(const mesh::PolyMesh& mesh, std::span<const double> flux,
                                   std::span<const double> phi, std::span<const double> beta,
                                   std::span<const double> inflowValues, std::span<double> faceFlux);

/// The Jacobian of the theta-method with the weights frozen:
///     M = V/dt + theta * A(beta),
/// A(beta) the convection operator of convectiveDivergence for fixed beta.
/// For Co < 1 it is diagonally dominant; solved approximately by symmetric
/// Gauss-Seidel sweeps. Rows are stored per cell (CSR, pattern built once).
/// For threads the cells are cut into chunks of sweepChunk consecutive cells,
/// coloured so that no two chunks of a colour are coupled: a sweep relaxes
/// the colours in turn, the chunks of one colour at the same time, each
/// chunk's cells in order. The ordering is the mesh's, so the result is the
/// same for any thread count; a mesh of one chunk gets the lexicographic sweep.
class NUMELS_API ConvectionOperator {
public:
    /// Cells per chunk of the coloured sweep.
    static constexpr Index sweepChunk = 1024;

    /// The sparsity pattern (cell neighbours) of a mesh; call once.
    void setPattern(const mesh::PolyMesh& mesh);
    /// Refill the coefficients for a flux, weights, time step and theta.
    void build(const mesh::PolyMesh& mesh, std::span<const double> flux, std::span<const double> beta, double deltaT,
               double theta);
    /// x <- symmetric Gauss-Seidel sweeps on M x = rhs, starting from x; on a
    /// distributed mesh over the owned rows, ghost entries of x held fixed.
    void sweep(std::span<const double> rhs, std::span<double> x, int sweeps) const;

private:
    void colourChunks(Index nCells);

    std::vector<double> diag_;
    Index nRelaxed_ = 0;            ///< the rows a sweep relaxes (the owned cells)
    std::vector<Index> start_;      ///< CSR offsets of each cell's off-diagonal entries
    std::vector<Index> column_;
    std::vector<double> coeff_;
    std::vector<Index> ownerSlot_;  ///< per internal face: the slot of the neighbour in the owner's row
    std::vector<Index> neighbourSlot_;
    std::vector<Index> colourStart_;  ///< chunks_ of colour k: [colourStart_[k], colourStart_[k + 1])
    std::vector<Index> chunks_;       ///< chunk ids, grouped by colour, increasing within one
};

}  // namespace numels::fvm
