#include "mesh/FloatingEquilibrium.hpp"

#include "InputError.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace numels::mesh {

namespace {

constexpr int maxIterations = 50;
constexpr double tolerance = 1e-10;  // of the residuals, relative to the weight and the hull's size

WaterPlane planeOf(const Eigen::Vector3d& q) {  // q = (h, tan trim, tan heel)
    return {Vec3(0, 0, q[0]), Vec3(-q[1], q[2], 1).normalized()};
}

}  // namespace

FloatingPosition floatingEquilibrium(const PolyMesh& mesh, const std::vector<Index>& patches, bool mirrorY,
                                     double mass, const Vec3& G, double rho) {
    if (mirrorY && std::abs(G.y()) > 0)
        throw InputError("the centre of gravity (y = " + std::to_string(G.y()) +
                         " m) is off the centre plane of a half hull, which floats upright; put it at y = 0");
    // The hull's extent sets the scales: the highest point is where it is full.
    double lowest = 1e300, highest = -1e300, size = 0;
    for (Index p : patches) {
        const Patch& patch = mesh.patches()[p];
        for (Index f = patch.start; f < patch.start + patch.size; ++f)
            for (Index q : mesh.faces()[f]) {
                lowest = std::min(lowest, mesh.points()[q].z());
                highest = std::max(highest, mesh.points()[q].z());
                size = std::max(size, mesh.points()[q].norm());
            }
    }
    lowest = mesh.communicator().min(lowest);
    highest = mesh.communicator().max(highest);
    size = mesh.communicator().max(size);
    const double full = rho * hullHydrostatics(mesh, patches, {Vec3(0, 0, highest), Vec3::UnitZ()}, mirrorY).volume;
    if (!(mass > 0) || mass >= full) {
        std::ostringstream s;
        s << "a hull of " << mass << " kg does not float: the whole of its surface up to the top of the mesh "
          << "displaces " << full << " kg";
        throw InputError(s.str());
    }

    // The residuals: buoyancy less weight, and B's offset from the normal through G.
    auto residual = [&](const Eigen::Vector3d& q, HullHydrostatics* at = nullptr) {
        const WaterPlane plane = planeOf(q);
        const HullHydrostatics h = hullHydrostatics(mesh, patches, plane, mirrorY);
        if (at) *at = h;
        const Vec3 n = plane.up;
        const Vec3 along = (Vec3::UnitX() - Vec3::UnitX().dot(n) * n).normalized(), across = n.cross(along);
        const Vec3 offset = h.volume > 0 ? Vec3(h.centreOfBuoyancy - G) : Vec3::Zero();
        return Eigen::Vector3d((rho * h.volume - mass) / mass, offset.dot(along) / size, offset.dot(across) / size);
    };
    // Start level, at the draft of the mean waterplane.
    Eigen::Vector3d q(lowest + 0.5 * (highest - lowest), 0, 0);
    FloatingPosition result;
    for (int it = 1; it <= maxIterations; ++it) {
        Eigen::Vector3d r = residual(q, &result.hydrostatics);
        result.iterations = it;
        if (r.norm() < tolerance) break;
        Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
        const double steps[3] = {1e-6 * size, 1e-6, 1e-6};
        const int n = mirrorY ? 2 : 3;  // a half hull keeps heel 0
        for (int c = 0; c < n; ++c) {
            Eigen::Vector3d dq = q;
            dq[c] += steps[c];
            J.col(c) = (residual(dq) - r) / steps[c];
        }
        if (mirrorY) {  // heel stays 0
            J.row(2) = Eigen::RowVector3d(0, 0, 1);
            r[2] = 0;
        }
        Eigen::Vector3d delta = -J.fullPivLu().solve(r);
        // Keep the plane within the hull's height, halving a step that leaves it.
        while (q[0] + delta[0] <= lowest || q[0] + delta[0] >= highest) delta *= 0.5;
        q += delta;
        if (it == maxIterations)
            throw InputError("the floating position was not found in " + std::to_string(maxIterations) +
                             " Newton steps (residual " + std::to_string(r.norm()) +
                             "): is the centre of gravity so high that the hull capsizes?");
    }
    result.sinkage = q[0];
    result.trimDegrees = std::atan(q[1]) * 180 / std::numbers::pi;
    result.heelDegrees = std::atan(q[2]) * 180 / std::numbers::pi;
    result.plane = planeOf(q);
    return result;
}

}  // namespace numels::mesh
