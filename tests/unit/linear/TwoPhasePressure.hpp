#pragma once
// Test and benchmark helper: the pressure equation of a two-phase flow as the
// twoPhase projection builds it (p_rgh with 1/rho at the faces), on a 3-D box
// block mesh with water below an inclined plane and air above:
//   sum_f (|Sf| / |d_f|) (p_N - p_P) / rho_f = div(phi*)
// rho = alpha rho_water + (1 - alpha) rho_air per cell (1000 and 1.205: ratio
// 830), alpha the fraction of the cell's height below z = level + slope x,
// rho_f linearly interpolated; p_rgh = 0 on the top (an atmosphere) or, for a
// closed box, zero gradient everywhere (a semidefinite matrix). The matrix is
// stored as -laplacian (positive definite); b is the divergence of the face
// flux of a smooth swirling velocity, so it sums to zero in a closed box.
#include "fvm/LduSystem.hpp"
#include "mesh/PolyMesh.hpp"

#include <memory>

namespace numels::testing {

/// nx x ny x nz cells on [0, lx] x [0, ly] x [0, lz]; patch "top" (z+), "walls" the rest.
std::unique_ptr<mesh::PolyMesh> box(int nx, int ny, int nz, double lx, double ly, double lz);

struct TwoPhaseSettings {
    double rhoWater = 1000.0;
    double rhoAir = 1.205;
    double level = 0.55;   ///< plane height at x = 0 [m]
    double slope = 0.1;    ///< dz/dx of the plane
    bool openTop = true;   ///< false: a closed box, semidefinite
};

/// The p_rgh equation of the box (cell height lz / nz).
fvm::LduSystem twoPhasePressure(const mesh::PolyMesh& mesh, double cellHeight, const TwoPhaseSettings& s = {});

}  // namespace numels::testing
