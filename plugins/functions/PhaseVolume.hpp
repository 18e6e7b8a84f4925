#pragma once
// phaseVolume: the volume of phase 1, V = sum over cells of alpha V_c [m3],
// every step, and its change relative to the first step, (V - V_0) / V_0
// (not a number when V_0 = 0): the conservation check of a VoF run. One row
// a step in output/history/<name>.csv: "t [s]", "<field> volume [m3]",
// "relative change". A restarted run takes V_0 from the history it resumes,
// so its column continues the one of the run that stopped (to the 12
// digits the history keeps). On a distributed run each rank sums its owned
// cells, the ranks' sums are added, and rank 0 writes the file.
//   {"type": "phaseVolume", "name": "water"}                  // field alpha
#include "MasterHistory.hpp"
#include "algorithm/FunctionObject.hpp"

#include <memory>
#include <optional>

namespace numels::functions {

class PhaseVolume : public algorithm::FunctionObject {
public:
    PhaseVolume(const algorithm::FunctionContext& context, const Dict& dict);
    static ParamSpec parameters();
    void execute(double time, bool writeTime) override;

private:
    /// The first volume of the history being resumed, if it has a row.
    std::optional<double> resumedFirstVolume() const;

    const mesh::PolyMesh& mesh_;
    const fields::FieldStore& store_;
    std::string field_;
    std::filesystem::path file_;
    std::optional<double> resumeAfter_;
    std::unique_ptr<MasterHistory> history_;
    double firstVolume_ = 0;
};

}  // namespace numels::functions
