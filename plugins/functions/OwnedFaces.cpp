#include "OwnedFaces.hpp"

#include "parallel/Communicator.hpp"

#include <cstdint>

namespace numels::functions {

std::vector<Index> wholePatchSizes(const mesh::PolyMesh& mesh) {
    const auto& patches = mesh.patches();
    std::vector<std::int64_t> counts(patches.size(), 0);
    for (std::size_t p = 0; p < patches.size(); ++p) {
        if (patches[p].type == mesh::PatchType::halo) continue;
        for (Index f = patches[p].start; f < patches[p].start + patches[p].size; ++f)
            if (ownsFace(mesh, f)) ++counts[p];
    }
    mesh.communicator().sum(counts);
    return {counts.begin(), counts.end()};
}

}  // namespace numels::functions
