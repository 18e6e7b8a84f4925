#include "mesh/Patch.hpp"

#include "InputError.hpp"

namespace numels::mesh {

std::string toString(PatchType type) {
    switch (type) {
    case PatchType::patch: return "patch";
    case PatchType::wall: return "wall";
    case PatchType::empty: return "empty";
    case PatchType::symmetry: return "symmetry";
    case PatchType::halo: return "halo";
    }
    return "patch";
}

PatchType parsePatchType(const std::string& name, const std::string& where) {
    if (name == "patch") return PatchType::patch;
    if (name == "wall") return PatchType::wall;
    if (name == "empty") return PatchType::empty;
    if (name == "symmetry" || name == "symmetryPlane") return PatchType::symmetry;
    throw InputError(where + ": unknown patch type \"" + name + "\"; valid patch types: empty, patch, symmetry, wall");
}

}  // namespace numels::mesh
