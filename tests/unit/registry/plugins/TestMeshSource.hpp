#pragma once
// A meshSource that builds nothing, for the test plugins of the loader tests
// (each registers it under names of its own; nothing ever constructs it).
#include "mesh/MeshSource.hpp"

namespace numels::test {

class NoMesh : public mesh::MeshSource {
public:
    NoMesh(const mesh::MeshSourceContext&, const Dict&) {}
    std::unique_ptr<mesh::PolyMesh> build() const override { return nullptr; }
};

}  // namespace numels::test
