#include "OwnedPointCells.hpp"

#include "fields/CellLocator.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/GlobalCells.hpp"

#include <algorithm>
#include <limits>

namespace numels::functions {

PointCells locatePoints(const mesh::PolyMesh& mesh, std::span<const Vec3> points) {
    const auto& C = mesh.geometry().C;
    const Index nOwned = mesh.nOwnedCells();
    // The squared radius of each owned cell's sphere about C through its
    // furthest point: a cell can hold only the points within it.
    std::vector<double> radius2(static_cast<std::size_t>(nOwned), 0.0);
    for (Index c = 0; c < nOwned; ++c)
        for (Index f : mesh.cellFaces()[c])
            for (Index p : mesh.facePoints(f, c))
                radius2[c] = std::max(radius2[c], (mesh.points()[p] - C[c]).squaredNorm());
    constexpr double tie = 1e-9;  // of a cell's squared size: far above round-off, far below any real difference
    const double none = std::numeric_limits<double>::infinity();
    const std::size_t n = points.size();
    std::vector<double> distance(n, none), slack(n, 0.0), global(n, none);
    PointCells located;
    located.cell.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i)
        for (Index c = 0; c < nOwned; ++c) {
            const double d = (C[c] - points[i]).squaredNorm();
            if (d > radius2[c] * (1 + 1e-9) || d > distance[i] + tie * radius2[c]) continue;
            const auto id = static_cast<double>(parallel::globalCellIndex(mesh, c));
            const bool nearer = d < distance[i] - tie * radius2[c];
            if ((nearer || id < global[i]) && fields::cellContains(mesh, c, points[i])) {
                distance[i] = std::min(d, distance[i]);
                slack[i] = tie * radius2[c];
                global[i] = id;
                located.cell[i] = c;
            }
        }
    // The nearest centre over the ranks, then the lowest global cell among those as near.
    std::vector<double> nearest = distance;
    mesh.communicator().min(nearest);
    for (std::size_t i = 0; i < n; ++i)
        if (distance[i] > nearest[i] + slack[i]) global[i] = none;
    std::vector<double> winner = global;
    mesh.communicator().min(winner);
    for (std::size_t i = 0; i < n; ++i) {
        located.inMesh.push_back(nearest[i] < none);
        if (located.cell[i] >= 0 && global[i] != winner[i]) located.cell[i] = -1;
    }
    return located;
}

}  // namespace numels::functions
