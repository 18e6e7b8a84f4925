#include "PrescribedMeshMotion.hpp"

#include "registry/Registrar.hpp"

namespace numels::motion {

ParamSpec PrescribedMeshMotion::parameters() {
    ParamSpec s = body::PrescribedMotion::parameters();
    s.optional("centre", ParamType::vector, "m",
               "the point the motion moves and the rotations turn about (mesh coordinates; default the origin, "
               "for a body its centre of mass)");
    return s;
}

PrescribedMeshMotion::PrescribedMeshMotion(const MeshMotionContext& context, const Dict& dict)
    : motion_(body::PrescribedMotion::read(dict)) {
    if (context.body && dict.has("centre"))
        dict.fail("a body's motion moves its centre of mass (bodies[i].centreOfMass): remove \"centre\"", "centre");
    start_.position = context.body ? context.body->get<Vec3>("centreOfMass")
                      : dict.has("centre") ? dict.get<Vec3>("centre")
                                           : Vec3::Zero();
}

MeshPlacement PrescribedMeshMotion::at(double t) const { return {motion_.at(start_, t), start_.position, true}; }

namespace {
const registry::Registrar<MeshMotion, PrescribedMeshMotion> registerPrescribed{
    "prescribed", "the mesh moved by given functions of time (sine, constantVelocity, table per DoF)",
    PrescribedMeshMotion::parameters()};
}

}  // namespace numels::motion
