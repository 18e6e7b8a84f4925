#pragma once
// What the benchmarks share for thread speed-ups: the list of thread counts
// of the command line, the fastest of repeated runs, and the table of
// speed-ups (time on the first count / time on each other count) of the
// whole step and of each stage.
#include "Types.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace numels::benchmarks {

/// "1,2" -> {1, 2}.
inline std::vector<int> threadList(const std::string& text) {
    std::vector<int> out;
    std::stringstream s(text);
    std::string item;
    while (std::getline(s, item, ',')) {
        const int n = std::stoi(item);
        if (n < 1) throw std::invalid_argument("thread counts must be >= 1, found " + item);
        out.push_back(n);
    }
    if (out.empty()) throw std::invalid_argument("no thread count in \"" + text + "\"");
    return out;
}

/// µs per cell per step of the whole step and of each stage, with what else a row reports.
struct StageTimes {
    std::vector<double> perCellStep;  ///< [0]: whole step, then the stages
    Index cells = 0;
    long steps = 0;
    double iterations = 0, volumeChange = 0;
    std::vector<double> extra;

    /// Keep each stage's fastest run (the machine is shared: the fastest is the least disturbed).
    void keepFastest(const StageTimes& t) {
        if (perCellStep.empty()) {
            *this = t;
            return;
        }
        for (std::size_t k = 0; k < perCellStep.size(); ++k) perCellStep[k] = std::min(perCellStep[k], t.perCellStep[k]);
    }
};

class SpeedUps {
public:
    SpeedUps(std::vector<std::string> stages, std::vector<int> threads)
        : stages_(std::move(stages)), threads_(std::move(threads)) {}

    void add(const std::string& label, const std::vector<StageTimes>& perThreadCount) {
        rows_.push_back({label, perThreadCount});
    }

    void print() const {
        if (threads_.size() < 2) return;
        std::printf("\nspeed-up, time on %d thread(s) / time on N threads\n\n| run | threads |", threads_[0]);
        for (const auto& s : stages_) std::printf(" %s |", s.c_str());
        std::printf("\n|---|---|");
        for (std::size_t k = 0; k < stages_.size(); ++k) std::printf("---|");
        std::printf("\n");
        for (const auto& [label, times] : rows_)
            for (std::size_t i = 1; i < threads_.size(); ++i) {
                std::printf("| %s | %d |", label.c_str(), threads_[i]);
                for (std::size_t k = 0; k < stages_.size(); ++k) {
                    const double a = times[0].perCellStep[k], b = times[i].perCellStep[k];
                    if (b > 0) std::printf(" %.2f |", a / b);
                    else std::printf(" - |");
                }
                std::printf("\n");
            }
    }

private:
    struct Row {
        std::string label;
        std::vector<StageTimes> times;
    };
    std::vector<std::string> stages_;
    std::vector<int> threads_;
    std::vector<Row> rows_;
};

}  // namespace numels::benchmarks
