#pragma once
// Joins structured blocks into one polyhedral mesh: points of different
// blocks that coincide (to 1e-9 of the bounding-box diagonal) are merged,
// block-side faces that meet become internal faces, and every other side
// face goes to the patch its block names for it. Cells are numbered block by
// block, i fastest; boundary faces are grouped by patch in the order given.
//
//   const auto mesh = assembleBlocks({&block0, &block1}, {{"inlet", PatchType::patch}, {"hull", PatchType::wall}});
//
// Errors (InputError, naming the block through whereBlock/whereSides): a face
// shared by three sides, a cell that meets itself, a named side face that
// another block shares, a boundary face without a patch.
#include "StructuredBlock.hpp"
#include "mesh/Patch.hpp"
#include "mesh/PolyMesh.hpp"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace numels::mesh {

std::unique_ptr<PolyMesh> assembleBlocks(const std::vector<const StructuredBlock*>& blocks,
                                         const std::vector<std::pair<std::string, PatchType>>& patches);

}  // namespace numels::mesh
