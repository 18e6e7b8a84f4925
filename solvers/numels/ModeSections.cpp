#include "ModeSections.hpp"

#include "algorithm/AlphaEquation.hpp"
#include "algorithm/AlphaTransport.hpp"
#include "algorithm/FunctionObject.hpp"
#include "algorithm/IncompressibleFlow.hpp"
#include "algorithm/RunOutput.hpp"
#include "algorithm/TimeLoop.hpp"
#include "algorithm/TwoPhaseFlow.hpp"
#include "linear/LinearSolver.hpp"
#include "registry/Registry.hpp"

namespace numels::cli {

namespace {

using dictionary::ParamSpec;
using dictionary::ParamType;

/// A plugin's dictionary checked as Registry::create() checks it, without
/// constructing the plugin (that may need the mesh).
template <class Base> void checkPlugin(const Dict& d) {
    const std::string name = registry::typeOf(d, Base::family);
    const auto& entry = registry::Registry<Base>::instance().entry(name, d.isString() ? d : d.sub("type"));
    if (d.isString()) return;
    ParamSpec spec = entry.params;
    spec.optional("type", ParamType::string, "", "the name of this " + std::string(Base::family));
    d.validated(spec, name);
}

}  // namespace

std::vector<ModeSections> modeSections() {
    using namespace algorithm;
    ParamSpec alphaSolvers;
    alphaSolvers.optional("alpha", ParamType::object, nlohmann::json::object(), "", "settings of the alpha equation");
    return {
        {"alphaTransport", AlphaTransport::physicsParameters(), AlphaTransport::schemesParameters(), alphaSolvers,
         AlphaTransport::solverParameters()},
        {"incompressible", IncompressibleFlow::physicsParameters(), IncompressibleFlow::schemesParameters(),
         IncompressibleFlow::solverParameters(), std::nullopt},
        {"twoPhase", TwoPhaseFlow::physicsParameters(), TwoPhaseFlow::schemesParameters(),
         TwoPhaseFlow::solverParameters(), AlphaEquation::parameters()},
    };
}

void checkBeforeMesh(const algorithm::Case& c) {
    // The defaults these checks fill in are noted again when the run reads
    // the sections: keep the log's list of defaults to one line each.
    auto& notes = c.dict().notes().lines;
    const std::size_t noted = notes.size();
    algorithm::TimeLoop::checkBeforeMesh(c);  // time, output, the model's name
    const Dict physics = c.section("physics");
    const std::string model = physics.has("model") ? physics.get<std::string>("model") : "";
    for (const auto& m : modeSections()) {
        if (m.model != model) continue;
        physics.validated(m.physics, "physics");
        c.section("schemes").validated(m.schemes, "schemes");
        const Dict solvers = c.section("solvers").validated(m.solvers, "solvers");
        for (const auto& p : m.solvers.params()) {
            if (!solvers.has(p.name)) continue;
            const Dict s = solvers.sub(p.name);
            if (p.name == "alpha" && m.alphaSolver) s.validated(*m.alphaSolver, "solvers.alpha");
            else if (p.type == ParamType::any && (s.isString() || (s.isObject() && s.has("type"))))
                checkPlugin<linear::LinearSolver>(s);
        }
    }
    const Dict output = c.section("output").validated(algorithm::RunOutput::parameters({}), "output");
    for (const Dict& f : output.list("functions")) checkPlugin<algorithm::FunctionObject>(f);
    notes.resize(noted);
}

}  // namespace numels::cli
