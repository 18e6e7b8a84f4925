#include "BlockMesh.hpp"

#include "InputError.hpp"
#include "BlockAssembly.hpp"
#include "dictionary/Suggest.hpp"
#include "registry/Registrar.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>

namespace numels::mesh {


ParamSpec BlockMesh::parameters() {
    ParamSpec spec;
    spec.required("blocks", ParamType::objectList, "",
                  "the blocks: {\"min\", \"max\"} or {\"vertices\"}, with \"cells\", \"grading\", \"patches\"")
        .required("patches", ParamType::object, "",
                  "every patch with its type: {\"inlet\": {\"type\": \"patch\"}, ...}")
        .optional("scale", ParamType::number, 1.0, "", "factor applied to all coordinates")
        .optional("refinement", ParamType::number, 1.0, "",
                  "factor applied to every block's cell counts, rounded (2: twice as fine; 0.5: half); "
                  "a direction of one cell, the empty one of a 2-D case, stays one cell");
    return spec;
}

BlockMesh::BlockMesh(const MeshSourceContext&, const Dict& dict) {
    const double scale = dict.get<double>("scale");
    if (!(scale > 0)) dict.fail("expected a positive factor, found " + Dict::show(dict.json().at("scale")), "scale");

    const Dict declared = dict.sub("patches");
    ParamSpec patchSpec;
    patchSpec.choice("type", {"empty", "patch", "symmetry", "symmetryPlane", "wall"}, "", "the patch type");
    std::vector<std::string> declaredNames;
    for (const auto& name : declared.keys()) {
        const Dict p = declared.sub(name).validated(patchSpec, "patch \"" + name + "\"");
        patches_.emplace_back(name, parsePatchType(p.get<std::string>("type"), p.where("type")));
        declaredNames.push_back(name);
    }

    const auto list = dict.list("blocks");
    if (list.empty()) dict.fail("expected at least one block", "blocks");
    const double refinement = dict.get<double>("refinement");
    if (!(refinement > 0))
        dict.fail("expected a positive factor, found " + Dict::show(dict.json().at("refinement")), "refinement");
    for (const auto& b : list) blocks_.emplace_back(b, scale, refinement);

    std::set<std::string> used;
    long long nCells = 0, nPoints = 0;
    for (const auto& b : blocks_) {
        nCells += b.nCells();
        nPoints += b.nPoints();
        for (int s = 0; s < HexBlock::nSides; ++s) {
            const std::string& name = b.patch(s);
            if (name.empty()) continue;
            if (std::find(declaredNames.begin(), declaredNames.end(), name) == declaredNames.end())
                throw InputError(b.whereSides() + "." + HexBlock::sideNames()[s] + ": patch \"" + name +
                                 "\" is not declared in mesh.patches;" + dictionary::didYouMean(name, declaredNames) +
                                 "\n  declared patches: " + dictionary::joinNames(declaredNames) +
                                 "\n  declare it with its type, e.g. \"" + name + "\": {\"type\": \"wall\"}");
            used.insert(name);
        }
    }
    if (nPoints > std::numeric_limits<Index>::max() / 4)
        dict.fail("too many cells (" + std::to_string(nCells) + ") for the mesh index type (build with NUMELS_INDEX64)",
                  "blocks");
    for (const auto& name : declaredNames)
        if (!used.count(name)) {
            std::vector<std::string> others(used.begin(), used.end());
            declared.fail("patch \"" + name + "\" is declared but no block side names it;" +
                              dictionary::didYouMean(name, others) + "\n  remove it, or name it on a block side",
                          name);
        }
}

std::unique_ptr<PolyMesh> BlockMesh::build() const {
    std::vector<const StructuredBlock*> blocks;
    for (const auto& b : blocks_) blocks.push_back(&b);
    return assembleBlocks(blocks, patches_);
}

namespace {
const registry::Registrar<MeshSource, BlockMesh> registerBlock{
    "block", "multi-block hexahedral generator (boxes or 8-vertex blocks, simpleGrading)", BlockMesh::parameters()};
}

}  // namespace numels::mesh
