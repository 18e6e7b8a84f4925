#pragma once
// Plugin family `motion`: how the whole mesh moves with the body it is
// attached to, chosen by the case's `motion` section (DESIGN.md §1-2):
//   "motion": {"type": "prescribed", "centre": [0.5, 0, 0.3],
//              "heave": {"type": "sine", "amplitude": 0.02, "period": 1.1}}
// `fixed` (the default, in the core) keeps it at rest; `prescribed`
// (plugins/motion) moves it by given functions of time. A motion gives the
// mesh's placement at any time (MeshPlacement.hpp).
#include "Export.hpp"
#include "dictionary/Dict.hpp"
#include "motion/MeshPlacement.hpp"
#include "registry/Registry.hpp"

#include <memory>

namespace numels::motion {

struct MeshMotionContext {};

class NUMELS_API MeshMotion {
public:
    using Context = MeshMotionContext;
    static constexpr std::string_view family = "motion";
    static constexpr std::string_view familyDescription = "how the body-attached mesh moves (the case's motion section)";
    virtual ~MeshMotion() = default;
    /// The placement at time t.
    virtual MeshPlacement at(double t) const = 0;
};

/// The case's `motion` (fixed when the section is absent), its keys checked.
NUMELS_API std::unique_ptr<MeshMotion> makeMeshMotion(const Dict& caseDict);

}  // namespace numels::motion

extern template class numels::registry::Registry<numels::motion::MeshMotion>;
