#pragma once
// probes: field values at fixed points every time step, one row a step in
// output/history/<name>.csv ("t [s]", then e.g. "U_x@1", ...).
//   {"type": "probes", "name": "centre", "fields": ["U", "p"], "points": [[0.5, 0.5, 0.005]]}
#include "FieldSampler.hpp"
#include "algorithm/FunctionObject.hpp"
#include "io/CsvHistory.hpp"

#include <memory>
#include <optional>

namespace numels::functions {

class Probes : public algorithm::FunctionObject {
public:
    Probes(const algorithm::FunctionContext& context, const Dict& dict);
    static ParamSpec parameters();
    void execute(double time, bool writeTime) override;

private:
    FieldSampler sampler_;
    std::filesystem::path file_;
    std::optional<double> resumeAfter_;
    std::unique_ptr<io::CsvHistory> history_;
};

/// A list of 3-vectors from a dictionary key (points of probes).
std::vector<Vec3> readPoints(const Dict& dict, const std::string& key);

}  // namespace numels::functions
