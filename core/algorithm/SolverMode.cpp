#include "algorithm/SolverMode.hpp"

#include "algorithm/Case.hpp"
#include "registry/RegistryImpl.hpp"

namespace numels::algorithm {

std::unique_ptr<SolverMode> makeSolverMode(const SolverModeContext& context) {
    const auto& modes = registry::Registry<SolverMode>::instance();
    const Dict physics = context.theCase.section("physics");
    if (!physics.has("model"))
        physics.fail("missing required key \"model\" (what is solved)\n  " + modes.validNamesLine());
    const std::string name = physics.get<std::string>("model");
    // The mode validates the whole physics section itself (its keys depend on the mode).
    return modes.entry(name, physics.sub("model")).make(context, physics);
}

}  // namespace numels::algorithm

template class numels::registry::Registry<numels::algorithm::SolverMode>;
