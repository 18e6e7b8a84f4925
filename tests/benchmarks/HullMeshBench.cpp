// The hull mesher's generation time and grid quality, per hull form and
// size: the mesh source of cases/wigley and cases/barge built in-process at
// refinements that give about 20 000, 95 000 and 1 000 000 cells (the
// source's own build, with its quality check; the fastest of REPEATS), and
// the quality report of the grid: non-orthogonality max and mean, skewness.
//   build/tests/hullMeshBench [REPEATS]     # here: 3
#include "CaseRunner.hpp"

#include "algorithm/Case.hpp"
#include "mesh/MeshQuality.hpp"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace numels;

int main(int argc, char** argv) {
    const int repeats = argc > 1 ? std::stoi(argv[1]) : 3;
    struct Size {
        std::string caseName;
        double refinement;
    };
    const std::vector<Size> sizes{{"wigley", 0.35}, {"wigley", 1.0}, {"wigley", 2.3},
                                  {"barge", 0.43},  {"barge", 1.15}, {"barge", 2.5}};
    std::printf("| form | refinement | cells | made in [s] | non-orthogonality max / mean [deg] | skewness |\n");
    std::printf("|---|---|---|---|---|---|\n");
    for (const auto& s : sizes) {
        const algorithm::Case c(verification::casesDir() / s.caseName,
                                {"mesh.refinement=" + verification::exactNumber(s.refinement)},
                                verification::plugins());
        double best = 1e300;
        std::unique_ptr<mesh::PolyMesh> mesh;
        for (int k = 0; k < repeats; ++k) {
            const auto t0 = std::chrono::steady_clock::now();
            mesh = c.buildMesh();
            best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        const auto q = mesh::checkQuality(*mesh);
        std::printf("| %s | %.2f | %d | %.3f | %.1f / %.1f | %.2f |\n", s.caseName.c_str(), s.refinement,
                    static_cast<int>(mesh->nCells()), best, q.maxNonOrthogonality, q.averageNonOrthogonality,
                    q.maxSkewness);
    }
    return 0;
}
