#pragma once
// `numels mesh`: build a case's mesh, print its quality and write it for
// inspection without solving: CASE/output/mesh/mesh.vtu (with each cell's
// volume and largest face non-orthogonality) and one STL surface a
// boundary patch (a hull's, for a viewer or another mesher; empty ones,
// the sides of a 2-D case, are left out).
#include "RunCommand.hpp"

namespace numels::cli {

int meshCommand(const CaseArguments& args, registry::PluginLoader& loader);

}  // namespace numels::cli
