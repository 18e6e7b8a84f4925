#pragma once
// Plugin family `zone`: a region near an outlet (or an inlet) where the flow
// is forced towards a target, so that waves leave the domain without coming
// back. Each zone gives, per cell and at a time, a relaxation rate r [1/s]
// and a target: the momentum equation gains r (u_target - u) per unit mass
// (implicit), and alpha, after its transport, relaxes as
// d(alpha)/dt = r_alpha (alpha_target - alpha) over the step (exactly, so it
// stays within [0, 1]). Zones are named in case.json and add up where they meet.
//   "zones": {"outlet": {"type": "relaxation", "from": [12, 0, 0], "to": [16, 0, 0], "target": "stillWater"}}
#include "Export.hpp"
#include "Types.hpp"
#include "dictionary/Dict.hpp"
#include "registry/Registry.hpp"

#include <span>
#include <string>

namespace numels::mesh {
class PolyMesh;
}
namespace numels::fields {
class FieldStore;
}

namespace numels::waves {

struct ZoneContext {
    const mesh::PolyMesh& mesh;
    const fields::FieldStore& fields;  ///< gravity, the wave, the placement
    std::string name;                  ///< the zone's key, for messages
};

class NUMELS_API Zone {
public:
    using Context = ZoneContext;
    static constexpr std::string_view family = "zone";
    static constexpr std::string_view familyDescription =
        "absorbing and forcing zones: relaxation towards still water or the wave, wave damping (case.json zones)";
    virtual ~Zone() = default;

    /// Adds to rate[c] [1/s] and rateTarget[c] (rate times the target
    /// velocity, mesh components) at time t, given the latest velocity U.
    virtual void addVelocityRelaxation(double t, std::span<const Vec3> U, std::span<double> rate,
                                       std::span<Vec3> rateTarget) const = 0;
    /// The same for alpha; a zone that leaves alpha alone adds nothing.
    virtual void addAlphaRelaxation(double /*t*/, std::span<double> /*rate*/, std::span<double> /*rateTarget*/) const {}
};

}  // namespace numels::waves

extern template class numels::registry::Registry<numels::waves::Zone>;
