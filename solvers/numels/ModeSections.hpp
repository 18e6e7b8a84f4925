#pragma once
// The keys of the sections whose keys depend on the solver mode (physics,
// schemes, solvers), for each built-in mode: `numels list physics|schemes|solvers`
// prints them, and checkBeforeMesh() checks a case against them before the mesh
// is built, so that a typo in any section is reported at once, not after the
// meshing of a large case. The specs are the modes' own (the ones their
// constructors validate with), so the two checks cannot disagree:
//   numels check big --set schemes.nonOrthogonalCorection=none   -> no mesh built
#include "algorithm/Case.hpp"
#include "dictionary/ParamSpec.hpp"

#include <optional>
#include <string>
#include <vector>

namespace numels::cli {

struct ModeSections {
    std::string model;
    dictionary::ParamSpec physics, schemes, solvers;
    std::optional<dictionary::ParamSpec> alphaSolver;  ///< solvers.alpha, where the mode has it
};

/// The built-in solver modes' sections, sorted by model name.
std::vector<ModeSections> modeSections();

/// Every key that needs no mesh: the time and output sections, the model's
/// physics, schemes and solvers sections, each linear solver's and function
/// object's type and keys. Throws InputError naming the key path.
void checkBeforeMesh(const algorithm::Case& c);

}  // namespace numels::cli
