#include "io/StlWriter.hpp"

#include "io/AtomicFile.hpp"
#include "mesh/PolyMesh.hpp"

#include <iomanip>

namespace numels::io {

void writeStl(const mesh::PolyMesh& mesh, const std::vector<Index>& patches, const std::filesystem::path& file) {
    std::filesystem::create_directories(file.parent_path());
    AtomicFile out(file);
    auto& s = out.stream();
    s << std::setprecision(9);
    const auto& points = mesh.points();
    auto vertex = [&](const Vec3& x) { s << "      vertex " << x.x() << ' ' << x.y() << ' ' << x.z() << '\n'; };
    for (Index p : patches) {
        const auto& patch = mesh.patches()[p];
        s << "solid " << patch.name << '\n';
        for (Index f = patch.start; f < patch.start + patch.size; ++f) {
            const auto face = mesh.faces()[f];
            const Vec3 centre = mesh.geometry().Cf[f];
            // Reversed order: the normal points out of the body, into the domain.
            for (std::size_t i = face.size(); i-- > 0;) {
                const Vec3& a = points[face[i]];
                const Vec3& b = points[face[i == 0 ? face.size() - 1 : i - 1]];
                Vec3 n = (a - centre).cross(b - centre);
                if (n.norm() > 0) n.normalize();
                s << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n    outer loop\n";
                vertex(centre);
                vertex(a);
                vertex(b);
                s << "    endloop\n  endfacet\n";
            }
        }
        s << "endsolid " << patch.name << '\n';
    }
    out.commit();
}

}  // namespace numels::io
