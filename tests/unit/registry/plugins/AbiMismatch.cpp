// A plugin built for another plugin ABI: registers "testAbiMismatch", and its
// hand-written manifest claims ABI pluginAbiVersion + 1. The loader must reject
// it and take the name back.
#include "TestMeshSource.hpp"

#include "registry/PluginManifest.hpp"
#include "registry/Registrar.hpp"

namespace {
const numels::registry::Registrar<numels::mesh::MeshSource, numels::test::NoMesh> registerAbiMismatch{
    "testAbiMismatch", "a test plugin with the wrong ABI", {}};
}

extern "C" __attribute__((visibility("default"))) const numels::PluginManifest* numels_plugin_manifest_v1() {
    static const numels::PluginManifest manifest{numels::pluginAbiVersion + 1, "libnumels_testAbiMismatch.so", "0",
                                                 "test"};
    return &manifest;
}
