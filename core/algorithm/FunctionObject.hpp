#pragma once
// Plugin family `function`: function objects that sample or post-process a
// run while it goes (OpenFOAM's functionObjects), listed in output.functions:
//   "output": {"functions": [{"type": "probes", "name": "gauges", "fields": ["alpha"],
//                             "points": [[0.5, 0.5, 0.005]]}]}
// Each writes under output/: per-step histories in output/history/<name>.csv,
// per-write-time files in output/<name>/.
#include "Export.hpp"
#include "dictionary/Dict.hpp"
#include "registry/Registry.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace numels::mesh {
class PolyMesh;
}
namespace numels::fields {
class FieldStore;
}

namespace numels::algorithm {

struct FunctionContext {
    const mesh::PolyMesh& mesh;
    const fields::FieldStore& fields;
    std::filesystem::path outputDir;
    /// Set on a restart: histories keep their rows up to this time and append.
    std::optional<double> resumeAfter;
};

class NUMELS_API FunctionObject {
public:
    using Context = FunctionContext;
    static constexpr std::string_view family = "function";
    static constexpr std::string_view familyDescription = "function objects that sample a run (output.functions)";
    virtual ~FunctionObject() = default;
    /// Called after every time step (and once at the start); `writeTime` is
    /// true where fields are written.
    virtual void execute(double time, bool writeTime) = 0;
};

/// The common keys of every function object: its name (file names) and type.
NUMELS_API ParamSpec functionParameters();

}  // namespace numels::algorithm

extern template class numels::registry::Registry<numels::algorithm::FunctionObject>;
