#pragma once
// Hydrostatics of a hull from the faces of its patches, for a water plane
// at any draft, heel and trim: displaced volume, centre of buoyancy, wetted
// area, waterplane area and centre of flotation, and the metacentric radii
// BM = I / V about the waterplane's longitudinal and transverse axes
// through the centre of flotation.
//
// Everything is a surface integral over the wetted part of the hull (the
// faces clipped at the plane): with the plane, the hull below it is closed,
// so V = int z n_z dA, int_V x dV = int x z n_z dA, ..., and the waterplane
// integrals are int_W f dA = -int_wet f n_z dA for f(x, y) (z up from the
// plane, n out of the hull). Each face is split into triangles about its
// centre and each clipped triangle integrated by its edge midpoints, exact
// for the quadratics that appear, so the figures are those of the faceted
// surface the mesh has. A half hull (the half domain's hull mesh) is
// mirrored about y = 0.
//
//   const auto h = hullHydrostatics(mesh, {mesh.findPatch("hull")}, {Vec3::Zero(), Vec3::UnitZ()}, true);
//   h.volume, h.centreOfBuoyancy, h.transverseMetacentricRadius ...
#include "Export.hpp"
#include "Types.hpp"

#include <vector>

namespace numels::mesh {

class PolyMesh;

struct WaterPlane {
    Vec3 point = Vec3::Zero();  ///< a point of the still-water plane, mesh coordinates
    Vec3 up = Vec3::UnitZ();    ///< unit normal, against gravity
};

struct HullHydrostatics {
    double volume = 0;                        ///< displaced [m3]
    Vec3 centreOfBuoyancy = Vec3::Zero();     ///< [m], mesh coordinates
    double wettedArea = 0;                    ///< [m2]
    double waterplaneArea = 0;                ///< [m2]
    Vec3 centreOfFlotation = Vec3::Zero();    ///< [m], on the plane
    double keelDepth = 0;                     ///< deepest wetted point below the plane [m]
    double transverseMetacentricRadius = 0;   ///< BM_T [m]
    double longitudinalMetacentricRadius = 0; ///< BM_L [m]
    /// KB: the centre of buoyancy above the deepest wetted point [m].
    double keelToBuoyancy = 0;
};

/// Over the faces of `patches` whose cells this process owns, summed over
/// the mesh's ranks (collective). The longitudinal axis is the mesh's x projected on the plane.
NUMELS_API HullHydrostatics hullHydrostatics(const PolyMesh& mesh, const std::vector<Index>& patches,
                                             const WaterPlane& plane, bool mirrorY);

}  // namespace numels::mesh
