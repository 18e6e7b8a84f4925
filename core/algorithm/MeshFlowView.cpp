#include "algorithm/MeshFlowView.hpp"

#include "fields/CellField.hpp"
#include "fields/CellLocator.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"

#include <limits>

namespace numels::algorithm {

std::vector<double> MeshFlowView::sample(const Vec3& point, bool vector) const {
    const Vec3 x = placement_.moving ? placement_.state.orientation.conjugate() * (point - placement_.state.position) +
                                           placement_.centre
                                     : point;
    const Index c = fields::findCell(mesh_, x);
    std::vector<double> v(5, 0.0);  // value (3 or 1), then a count of the ranks that hold it
    if (c >= 0 && c < mesh_.nOwnedCells()) {
        if (vector) {
            const Vec3 u = placement_.toInertialVector(U_[c]);
            for (int k = 0; k < 3; ++k) v[k] = u[k];
        } else {
            v[0] = rho_[c];
        }
        v[4] = 1.0;
    }
    mesh_.communicator().sum(v);
    if (v[4] == 0) return std::vector<double>(3, std::numeric_limits<double>::quiet_NaN());
    for (int k = 0; k < 3; ++k) v[k] /= v[4];  // a point on a face between two ranks' cells
    return v;
}

Vec3 MeshFlowView::velocity(const Vec3& point) const {
    const auto v = sample(point, true);
    return Vec3(v[0], v[1], v[2]);
}

double MeshFlowView::density(const Vec3& point) const { return sample(point, false)[0]; }

}  // namespace numels::algorithm
