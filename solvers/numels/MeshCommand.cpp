#include "MeshCommand.hpp"

#include "io/StlWriter.hpp"
#include "io/VtkWriter.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

namespace numels::cli {

namespace {

// The largest non-orthogonality [degrees] of each cell's internal faces.
std::vector<double> cellNonOrthogonality(const mesh::PolyMesh& mesh) {
    const auto& g = mesh.geometry();
    std::vector<double> angle(mesh.nCells(), 0.0);
    for (Index f = 0; f < mesh.nInternalFaces(); ++f) {
        const double c = g.d[f].dot(g.Sf[f]) / (g.d[f].norm() * g.magSf[f]);
        const double a = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
        for (Index cell : {mesh.owner()[f], mesh.neighbour()[f]}) angle[cell] = std::max(angle[cell], a);
    }
    return angle;
}

}  // namespace

int meshCommand(const CaseArguments& args, registry::PluginLoader& loader) {
    const algorithm::Case c(args.casePath, args.overrides, loader);
    const auto mesh = checkedMesh(c, true);
    const auto dir = c.dir() / "output" / "mesh";
    std::filesystem::create_directories(dir);

    const std::vector<double> volume(mesh->geometry().V.begin(), mesh->geometry().V.end());
    const std::vector<double> angle = cellNonOrthogonality(*mesh);
    io::VtkWriter(*mesh).write(dir / "mesh.vtu", {{"volume", 1, volume}, {"nonOrthogonality", 1, angle}}, 0.0);
    std::cout << "wrote " << (dir / "mesh.vtu").string() << " (cell arrays volume, nonOrthogonality [deg])\n";
    for (Index p = 0; p < static_cast<Index>(mesh->patches().size()); ++p) {
        const auto& patch = mesh->patches()[p];
        if (patch.type == mesh::PatchType::empty || patch.type == mesh::PatchType::halo || patch.size == 0) continue;
        const auto file = dir / (patch.name + ".stl");
        io::writeStl(*mesh, {p}, file);
        std::cout << "wrote " << file.string() << " (" << patch.size << " faces)\n";
    }
    return 0;
}

}  // namespace numels::cli
