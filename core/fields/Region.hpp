#pragma once
// Plugin family `region`: a part of space that sets initial values
// ("initial": {"alpha": {"value": 0, "regions": [{"type": "cylinder",
//   "centre": [0.5, 0.75, 0], "radius": 0.15, "value": 1}]}}).
// A region bounded by planes gives the exact fraction of a cell inside it
// (PlaneClipping.hpp); a curved one leaves volumeFraction to the default and
// is sampled through contains() (InitialValues.hpp).
#include "Export.hpp"
#include "Types.hpp"
#include "dictionary/Dict.hpp"
#include "fields/CellTetrahedra.hpp"
#include "registry/Registry.hpp"

#include <optional>
#include <span>

namespace numels::fields {

struct RegionContext {};

class NUMELS_API Region {
public:
    using Context = RegionContext;
    static constexpr std::string_view family = "region";
    static constexpr std::string_view familyDescription = "parts of space for initial values (initial.<field>.regions)";
    virtual ~Region() = default;
    virtual bool contains(const Vec3& x) const = 0;
    /// The fraction of a cell (its tetrahedra) inside the region, where the
    /// region can compute it; nullopt: sample contains() over the cell.
    virtual std::optional<double> volumeFraction(std::span<const Tetrahedron> /*cell*/) const { return std::nullopt; }
};

}  // namespace numels::fields

extern template class numels::registry::Registry<numels::fields::Region>;
