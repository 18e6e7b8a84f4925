#pragma once
// Plugin family `hullForm`: the shape of one hull for the `hull` mesh source
// ("mesh": {"type": "hull", "hull": {"form": {"type": "wigley", ...}}}).
//
// A form is given by its half sections. Hull axes: x forward, from the stern
// (x = -length/2) to the bow (x = +length/2), y to port (the half y >= 0 is
// described), z up, z = 0 the design waterline. At station x the section's
// contour runs from the keel up the side, parametrised by the contour
// coordinate s: s = z on the side, and below the part of the contour that is
// meshed in horizontal layers s keeps falling by the arc length travelled
// towards the keel (so a flat bottom still has a coordinate). s runs from
// keelCoordinate() up; above the hull's sheer the side is continued
// vertically, as the mesh's hull runs up through the domain top. An end of
// the hull is pointed (its section has no breadth: a stem, a stern post) or
// a transom (a flat end: the section there, carried beyond it, is the face
// a block behind it meets); below its chine coordinate the contour is the
// bottom, above it the side.
#include "Export.hpp"
#include "Types.hpp"
#include "dictionary/Dict.hpp"
#include "registry/Registry.hpp"

#include <limits>
#include <vector>
#include <string_view>

namespace numels::mesh {

struct HullFormContext {};

class NUMELS_API HullForm {
public:
    using Context = HullFormContext;
    static constexpr std::string_view family = "hullForm";
    static constexpr std::string_view familyDescription = "the shape of a hull the hull mesher grids (mesh.hull.form)";
    virtual ~HullForm() = default;

    virtual double length() const = 0;  ///< [m], stern to bow
    virtual double beam() const = 0;    ///< [m], greatest breadth at the waterline
    virtual double draft() const = 0;   ///< [m], keel below the design waterline
    /// The contour coordinate of the keel (s at the bottom of every section).
    virtual double keelCoordinate() const = 0;
    /// The point (y, z) of the section at station x with contour coordinate s
    /// (s >= keelCoordinate()); stations beyond the ends take the end section.
    virtual Eigen::Vector2d section(double x, double s) const = 0;
    /// The deck's height above the waterline [m] (infinite for a form drawn
    /// without one): the domain top must not be above it.
    virtual double freeboard() const { return std::numeric_limits<double>::infinity(); }
    /// A flat bottom (a barge's): the mesher runs the bottom's grid lines down
    /// to the domain bottom (a C-grid) instead of out to the side.
    virtual bool flatBottom() const { return false; }
    /// A flat end at the stern (x = -length/2) and at the bow, rather than a pointed one.
    virtual bool transomStern() const { return false; }
    virtual bool transomBow() const { return false; }
    /// The contour coordinate where the bottom meets the side (a chine, or
    /// the middle of a rounded bilge); what a transom's section is split at.
    virtual double chineCoordinate() const { return keelCoordinate(); }
    /// Contour coordinates that must be grid nodes, where the contour turns
    /// a corner or changes curvature (a chine; the two ends of a bilge).
    virtual std::vector<double> knuckles() const { return {}; }
};

}  // namespace numels::mesh

extern template class numels::registry::Registry<numels::mesh::HullForm>;
