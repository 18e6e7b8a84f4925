#pragma once
// Plugin family `force`: an external load on a rigid body, other than the
// flow's pressure and shear on its patches and its weight: thrusters,
// springs, dampers, constant loads, and a third party's propeller or rudder.
// A model gets the body's state, the time and read access to the flow near
// the body, and returns its force and moment about the centre of mass in
// inertial axes; the motion solver sums them. Points and directions given in
// case.json are body axes (x to the bow, y to port, z up, from the centre of
// mass) unless the key says otherwise; angles are degrees.
//   "bodies": [{..., "forces": [{"type": "thruster", "point": [-4.5, 1.5, 0.25], "thrust": 14500, "angle": 10}]}]
#include "Export.hpp"
#include "body/RigidBodyState.hpp"
#include "body/Wrench.hpp"
#include "dictionary/Dict.hpp"
#include "registry/Registry.hpp"

#include <string>

namespace numels::body {

/// Read access to the flow around a body, at inertial points: what a
/// propeller or rudder model needs for its inflow. Given by the coupled
/// solver; a uniform flow in tests.
class NUMELS_API FlowView {
public:
    virtual ~FlowView() = default;
    /// The fluid velocity [m/s] at an inertial point.
    virtual Vec3 velocity(const Vec3& point) const = 0;
    /// The mixture density [kg/m3] at an inertial point.
    virtual double density(const Vec3& point) const = 0;
};

struct ForceContext {
    std::string body;  ///< the body's name, for messages
};

class NUMELS_API ForceModel {
public:
    using Context = ForceContext;
    static constexpr std::string_view family = "force";
    static constexpr std::string_view familyDescription = "an external load on a body (bodies[i].forces)";
    virtual ~ForceModel() = default;

    /// Force and moment about the centre of mass, inertial axes, at `time` [s].
    virtual Wrench compute(const RigidBodyState& state, double time, const FlowView& flow) const = 0;
};

}  // namespace numels::body

extern template class numels::registry::Registry<numels::body::ForceModel>;
