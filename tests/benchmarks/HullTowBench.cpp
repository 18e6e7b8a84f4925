// The towed hulls on the hull mesher's grids: cases/wigley held fixed,
// cases/wigley/free.json with heave and pitch free (the mesh moving with the
// hull, coupling iterated) and cases/barge held fixed, each at REFINEMENT to
// END_TIME, the three run alternately REPEATS times. µs per cell per time
// step split into momentum, pressure, alpha, body (placing the mesh, the
// loads, the 6-DoF solve), other (time step, checks) and output; the
// coupling passes a step of the free hull. The runs are the loop's own
// run(), into a temporary folder; each row the fastest of the repeats.
//   build/tests/hullTowBench [END_TIME] [REPEATS] [REFINEMENT]     # here: 0.05 2 0.35
#include "CaseRunner.hpp"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace numels;

namespace {

struct Row {
    long steps = 0;
    double cells = 0, wall = 1e300, total = 0, momentum = 0, pressure = 0, alpha = 0, body = 0, output = 0,
           passes = 0;
};

Row runOnce(const std::string& caseName, const std::vector<std::string>& overrides) {
    verification::TwoPhaseRun r(caseName, overrides);
    const auto t0 = std::chrono::steady_clock::now();
    r.loop->run();
    Row row;
    row.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    row.steps = r.loop->steps();
    row.cells = static_cast<double>(r.mesh->nCells());
    const double perCellStep = 1e6 / (row.cells * static_cast<double>(row.steps));
    const auto stage = [&](const char* s) { return verification::stageSeconds(*r.loop, s) * perCellStep; };
    row.total = row.wall * perCellStep;
    row.momentum = stage("momentum");
    row.pressure = stage("pressure");
    row.alpha = stage("alpha");
    row.body = stage("body");
    row.output = stage("output");
    if (r.theCase->dict().has("bodies")) {
        const auto passes =
            verification::ReferenceTable::read(r.outputDir / "history" / "hull.csv").column("coupling iterations");
        for (double p : passes) row.passes += p / static_cast<double>(passes.size());
    }
    return row;
}

}  // namespace

int main(int argc, char** argv) {
    const double endTime = argc > 1 ? std::stod(argv[1]) : 0.05;
    const int repeats = argc > 2 ? std::stoi(argv[2]) : 2;
    const double refinement = argc > 3 ? std::stod(argv[3]) : 0.35;
    const std::vector<std::string> common{"time.endTime=" + verification::exactNumber(endTime),
                                          "mesh.refinement=" + verification::exactNumber(refinement),
                                          "time.writeInterval=1000", "output.progressInterval=0"};
    const std::vector<std::pair<std::string, std::string>> runs{
        {"wigley", "wigley, fixed"}, {"wigley/free.json", "wigley, heave and pitch free"}, {"barge", "barge, fixed"}};
    std::vector<Row> best(runs.size());
    for (int k = 0; k < repeats; ++k)
        for (std::size_t i = 0; i < runs.size(); ++i) {
            const Row row = runOnce(runs[i].first, common);
            if (row.wall < best[i].wall) best[i] = row;
        }
    std::printf("to t = %g s at refinement %g, fastest of %d alternated run(s)\n\n", endTime, refinement, repeats);
    std::printf("| case | cells | steps | passes a step | us/cell/step | momentum | pressure | alpha | body | other | "
                "output |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const Row& b = best[i];
        const double other = b.total - b.momentum - b.pressure - b.alpha - b.body - b.output;
        std::printf("| %s | %.0f | %ld | %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n", runs[i].second.c_str(),
                    b.cells, b.steps, b.passes > 0 ? std::to_string(b.passes).substr(0, 4).c_str() : "-", b.total,
                    b.momentum, b.pressure, b.alpha, b.body, other, b.output);
    }
    return 0;
}
