#pragma once
// lineSample: field values at evenly spaced points along a line at every
// write time, one CSV per time: output/<name>/<name>_<time>.csv with
// distance, x, y, z and the fields. On a distributed run each point is
// sampled by the rank that holds it and rank 0 writes the file.
//   {"type": "lineSample", "name": "verticalCentreline", "fields": ["U"],
//    "start": [0.5, 0, 0.005], "end": [0.5, 1, 0.005], "nPoints": 129}
#include "FieldSampler.hpp"
#include "algorithm/FunctionObject.hpp"

#include <memory>

namespace numels::functions {

class LineSample : public algorithm::FunctionObject {
public:
    LineSample(const algorithm::FunctionContext& context, const Dict& dict);
    static ParamSpec parameters();
    void execute(double time, bool writeTime) override;

private:
    std::string name_;
    std::filesystem::path folder_;
    Vec3 start_;
    const parallel::Communicator& communicator_;
    std::unique_ptr<FieldSampler> sampler_;
};

}  // namespace numels::functions
