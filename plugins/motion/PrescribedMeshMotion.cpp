#include "PrescribedMeshMotion.hpp"

#include "registry/Registrar.hpp"

namespace numels::motion {

ParamSpec PrescribedMeshMotion::parameters() {
    ParamSpec s = body::PrescribedMotion::parameters();
    s.optional("centre", ParamType::vector, nlohmann::json::array({0, 0, 0}), "m",
               "the point the motion moves and the rotations turn about (mesh coordinates)");
    return s;
}

PrescribedMeshMotion::PrescribedMeshMotion(const MeshMotionContext&, const Dict& dict)
    : motion_(body::PrescribedMotion::read(dict)) {
    start_.position = dict.get<Vec3>("centre");
}

MeshPlacement PrescribedMeshMotion::at(double t) const { return {motion_.at(start_, t), start_.position, true}; }

namespace {
const registry::Registrar<MeshMotion, PrescribedMeshMotion> registerPrescribed{
    "prescribed", "the mesh moved by given functions of time (sine, constantVelocity, table per DoF)",
    PrescribedMeshMotion::parameters()};
}

}  // namespace numels::motion
