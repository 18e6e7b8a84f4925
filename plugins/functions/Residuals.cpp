#include "Residuals.hpp"

#include "fields/FieldStore.hpp"
#include "linear/LinearSolver.hpp"
#include "mesh/PolyMesh.hpp"
#include "registry/Registrar.hpp"

namespace numels::functions {

ParamSpec Residuals::parameters() {
    ParamSpec s = algorithm::functionParameters();
    s.optional("equations", ParamType::stringList, "", "equations to report (default: all the run solves)");
    return s;
}

Residuals::Residuals(const algorithm::FunctionContext& context, const Dict& dict)
    : fields_(context.fields), file_(context.outputDir / "history" / (dict.get<std::string>("name") + ".csv")),
      resumeAfter_(context.resumeAfter), communicator_(context.mesh.communicator()) {
    equations_ = dict.has("equations") ? dict.get<std::vector<std::string>>("equations") : fields_.equationNames();
    if (equations_.empty()) dict.fail("this run solves no linear equations, so it has no residuals");
    try {
        for (const auto& e : equations_) fields_.solveStats(e);  // an unknown name fails here, before the run
    } catch (const InputError& e) {
        dict.fail(e.what(), "equations");
    }
}

void Residuals::execute(double time, bool) {
    if (!history_) {  // opened on first use, so that `numels check` writes nothing
        std::vector<std::string> columns{"t [s]"};
        for (const auto& e : equations_)
            for (const char* what : {" iterations", " initial residual", " final residual"}) columns.push_back(e + what);
        history_ = std::make_unique<MasterHistory>(communicator_, file_, columns, resumeAfter_);
    }
    std::vector<double> row{time};
    for (const auto& e : equations_) {
        const linear::SolveStats& s = fields_.solveStats(e);
        row.insert(row.end(), {static_cast<double>(s.iterations), s.initialResidual, s.finalResidual});
    }
    history_->row(row);
}

namespace {
const registry::Registrar<algorithm::FunctionObject, Residuals> registerResiduals{
    "residuals", "linear-solver iterations and residuals per step (output/history/<name>.csv)",
    Residuals::parameters()};
}

}  // namespace numels::functions
