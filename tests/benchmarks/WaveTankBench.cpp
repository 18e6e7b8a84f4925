// The numerical wave tank beside the dam break, in one run: cases/waveTank
// (12 480 cells: the wave generated at the inlet, the relaxation zone at the
// end, 21 gauges) to WAVE_END_TIME at time.maxGravityNumber 2, and
// cases/damBreakObstacle (2 268 cells) to 0.1 s, alternately REPEATS times.
// µs per cell per time step split into momentum (with the zones' relaxation),
// pressure, alpha (with the zones' alpha), other (the inlet conditions, time
// step, checks) and output (the gauges' histories); each row the fastest of
// the repeats. The runs are the loop's own run(), into a temporary folder.
//   build/tests/waveTankBench [WAVE_END_TIME] [REPEATS]     # here: 3 2
#include "CaseRunner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace numels;

namespace {

struct Row {
    long steps = 0;
    double cells = 0, total = 1e300, momentum = 0, pressure = 0, alpha = 0, output = 0;
};

Row runOnce(const std::string& caseName, const std::vector<std::string>& overrides) {
    verification::TwoPhaseRun r(caseName, overrides);
    const auto t0 = std::chrono::steady_clock::now();
    r.loop->run();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto stage = [&](const char* s) { return verification::stageSeconds(*r.loop, s); };
    Row row;
    row.steps = r.loop->steps();
    row.cells = static_cast<double>(r.mesh->nCells());
    const double perCellStep = 1e6 / (row.cells * static_cast<double>(row.steps));
    row.total = wall * perCellStep;
    row.momentum = stage("momentum") * perCellStep;
    row.pressure = stage("pressure") * perCellStep;
    row.alpha = stage("alpha") * perCellStep;
    row.output = stage("output") * perCellStep;
    return row;
}

}  // namespace

int main(int argc, char** argv) {
    const double waveEnd = argc > 1 ? std::stod(argv[1]) : 3.0;
    const int repeats = argc > 2 ? std::stoi(argv[2]) : 2;
    const std::vector<std::pair<std::string, std::vector<std::string>>> runs{
        {"waveTank", {"time.endTime=" + verification::exactNumber(waveEnd), "time.maxGravityNumber=2",
                      "time.writeInterval=1000"}},
        {"damBreakObstacle", {"time.endTime=0.1", "time.writeInterval=1000"}}};
    std::vector<Row> best(runs.size());
    for (int k = 0; k < repeats; ++k)
        for (std::size_t i = 0; i < runs.size(); ++i) {
            const Row row = runOnce(runs[i].first, runs[i].second);
            if (row.total < best[i].total) best[i] = row;
        }
    std::printf("| case | cells | steps | total | momentum | pressure | alpha | other | output |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const Row& b = best[i];
        const double other = b.total - b.momentum - b.pressure - b.alpha - b.output;
        std::printf("| %s | %.0f | %ld | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n", runs[i].first.c_str(), b.cells,
                    b.steps, b.total, b.momentum, b.pressure, b.alpha, other, b.output);
    }
    std::printf("(us per cell per time step; the fastest of %d)\n", repeats);
    return 0;
}
