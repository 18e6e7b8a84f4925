// A plugin that registers a name of its own ("testOnlyHere") and one that
// libnumels_mesh.so already has ("block"): rejected as a duplicate, it must
// leave neither behind, and "block" must stay libnumels_mesh.so's.
#include "TestMeshSource.hpp"

#include "registry/Registrar.hpp"

namespace {
const numels::registry::Registrar<numels::mesh::MeshSource, numels::test::NoMesh> registerOnlyHere{
    "testOnlyHere", "a name no other library has", {}};
const numels::registry::Registrar<numels::mesh::MeshSource, numels::test::NoMesh> registerBlock{
    "block", "a name libnumels_mesh.so has", {}};
}  // namespace
