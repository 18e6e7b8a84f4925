#pragma once
// probes: field values at fixed points every time step, one row a step in
// output/history/<name>.csv ("t [s]", then e.g. "U_x@1", ...). On a
// distributed run each point is sampled by the rank that holds it and rank 0
// writes the file.
//   {"type": "probes", "name": "centre", "fields": ["U", "p"], "points": [[0.5, 0.5, 0.005]]}
#include "FieldSampler.hpp"
#include "MasterHistory.hpp"
#include "algorithm/FunctionObject.hpp"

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
    const parallel::Communicator& communicator_;
    std::unique_ptr<MasterHistory> history_;
};

/// A list of 3-vectors from a dictionary key (points of probes).
std::vector<Vec3> readPoints(const Dict& dict, const std::string& key);

}  // namespace numels::functions
