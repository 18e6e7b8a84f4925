#pragma once
// The free-floating position of a hull: the water plane at which the
// buoyancy rho V g of the hull's faces (Hydrostatics.hpp) balances a mass m
// and the centre of buoyancy lies on the normal to the plane through the
// centre of gravity G. The hull stays where its mesh puts it; the plane
// moves: z = h + x tan(trim) - y tan(heel) in mesh coordinates, so h is the
// sinkage of the mesh's origin below the water, trim > 0 puts the bow (+x)
// down and heel > 0 the starboard side (-y). Newton's method on (h, trim,
// heel) with the hydrostatic stiffness by differences; a half hull
// (mirrored) floats upright, G on its centre plane.
//   const auto eq = floatingEquilibrium(mesh, {hull}, true, 7.26, G, 1000.0);
//   eq.sinkage, eq.trimDegrees, eq.plane, eq.hydrostatics.volume
#include "Export.hpp"
#include "mesh/Hydrostatics.hpp"

namespace numels::mesh {

struct FloatingPosition {
    double sinkage = 0;       ///< h [m]: the water plane's height at the mesh's origin
    double trimDegrees = 0;   ///< bow down positive
    double heelDegrees = 0;   ///< starboard (-y) down positive
    WaterPlane plane;         ///< the water plane in mesh coordinates
    HullHydrostatics hydrostatics;  ///< at that plane
    int iterations = 0;
};

/// Throws InputError naming what fails: a mass the whole hull cannot carry,
/// G off the centre plane of a mirrored half hull, no convergence.
NUMELS_API FloatingPosition floatingEquilibrium(const PolyMesh& mesh, const std::vector<Index>& patches, bool mirrorY,
                                                double mass, const Vec3& centreOfGravity, double rho);

}  // namespace numels::mesh
