#pragma once
// Plugin family `motion`: how the whole mesh moves with the body it is
// attached to, chosen by the case's `motion` section or by a body's
// (bodies[i].motion; DESIGN.md §1-2):
//   "motion": {"type": "prescribed", "centre": [0.5, 0, 0.3],
//              "heave": {"type": "sine", "amplitude": 0.02, "period": 1.1}}
// `fixed` (the default, in the core) keeps it at rest; `prescribed`
// (plugins/motion) moves it by given functions of time; `rigidBody6DoF`
// (core/motion/RigidBodyMotion.hpp) moves it as the loads on its body decide.
// A motion gives the mesh's placement (MeshPlacement.hpp).
//
// A motion the loads decide is `coupled`: the solver mode then calls, in the
// coupling iterations of each step (DESIGN.md §1),
//   predict(t, dt)           the pose at t + dt from the steps before
//   correct(loads)           a new pose from the fluid loads at the last one
//   accept(loads, t + dt)    the last pose is the state at t + dt
// and at(t + dt) gives the placement of the latest pose.
#include "Export.hpp"
#include "body/ForceModel.hpp"
#include "body/Wrench.hpp"
#include "dictionary/Dict.hpp"
#include "motion/MeshPlacement.hpp"
#include "registry/Registry.hpp"

#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace numels::motion {

struct MeshMotionContext {
    /// The body whose motion this is (bodies[i]: mass, inertia, centre of
    /// mass, forces), or null for the case's own `motion`.
    const Dict* body = nullptr;
    /// The acceleration of gravity, inertial (a body's weight).
    Vec3 gravity = Vec3::Zero();
};

/// One named load on a body, for its history (weight, a thruster, ...).
struct NamedLoad {
    std::string name;
    body::Wrench load;
};

class NUMELS_API MeshMotion {
public:
    using Context = MeshMotionContext;
    static constexpr std::string_view family = "motion";
    static constexpr std::string_view familyDescription = "how the body-attached mesh moves (the case's motion section)";
    virtual ~MeshMotion() = default;
    /// The placement at time t (a coupled motion: its latest pose).
    virtual MeshPlacement at(double t) const = 0;

    /// True for a motion the loads decide.
    virtual bool coupled() const { return false; }
    /// The step t -> t + dt begins: the pose at t + dt is predicted.
    virtual void predict(double /*t*/, double /*dt*/) {}
    /// A new pose at t + dt from the fluid's loads at the latest one (inertial
    /// axes, about the centre of mass); returns how much it moved the body,
    /// relative to its velocity (for the outer-corrector test).
    virtual double correct(const body::Wrench& /*fluidLoads*/, const body::FlowView& /*flow*/) { return 0.0; }
    /// The latest pose is the state at time t (the end of a step, or the
    /// start of the run), and these are the fluid's loads on it.
    virtual void accept(const body::Wrench& /*fluidLoads*/, const body::FlowView& /*flow*/, double /*t*/) {}
    /// The loads other than the fluid's at the accepted state: weight, force models.
    virtual std::vector<NamedLoad> otherLoads() const { return {}; }
    /// The arrays a checkpoint and a failed step keep (replicated on every rank).
    virtual std::vector<std::pair<std::string, std::span<double>>> stateArrays() { return {}; }
    /// The saved arrays came back (a restart, a failed step).
    virtual void stateRestored() {}
};

/// The case's `motion` (fixed when the section is absent), its keys checked.
NUMELS_API std::unique_ptr<MeshMotion> makeMeshMotion(const Dict& caseDict);

}  // namespace numels::motion

extern template class numels::registry::Registry<numels::motion::MeshMotion>;
