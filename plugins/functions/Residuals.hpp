#pragma once
// residuals: per time step, the linear solves of the equations a run solves
// (OpenFOAM's residuals function object), one row a step in
// output/history/<name>.csv: "t [s]", then per equation its iterations, the
// normalised residual of the initial guess and of the solution, of the
// step's last solve (for U: the last component of the last outer corrector).
//   {"type": "residuals", "name": "residuals", "equations": ["U", "p"]}
// Without "equations", every equation of the run. On a distributed run the
// solves' statistics are the whole system's, alike on every rank; rank 0
// writes them.
#include "MasterHistory.hpp"
#include "algorithm/FunctionObject.hpp"

#include <optional>
#include <memory>
#include <vector>

namespace numels::functions {

class Residuals : public algorithm::FunctionObject {
public:
    Residuals(const algorithm::FunctionContext& context, const Dict& dict);
    static ParamSpec parameters();
    void execute(double time, bool writeTime) override;

private:
    const fields::FieldStore& fields_;
    std::vector<std::string> equations_;
    std::filesystem::path file_;
    std::optional<double> resumeAfter_;
    const parallel::Communicator& communicator_;
    std::unique_ptr<MasterHistory> history_;
};

}  // namespace numels::functions
