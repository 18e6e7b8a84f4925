#pragma once
// A rank's part of a distributed mesh (LocalMesh builds it): the cells it owns
// come first, then two layers of ghost cells, copies of the neighbouring
// ranks' cells. Every face between an owned cell and a ghost is an ordinary
// internal face, so every operator and every plugin runs unchanged on the
// local mesh, and both ranks compute the same flux through it. Two layers let
// a gradient be right in the first layer and so a face value (CICSAM's donor
// and upwind cells) be right on every face of an owned cell. A ghost's value
// is its owner's, copied by HaloExchange after a field changes; the outer
// faces of the second layer form the patch `halo` (zero gradient), which no
// owned cell sees.
#include "Types.hpp"

#include <vector>

namespace numels::parallel {

class Communicator;

/// The cells exchanged with one neighbouring rank.
struct HaloNeighbour {
    int rank = 0;
    std::vector<Index> send;     ///< local owned cells whose values `rank` holds as ghosts, in its order
    std::vector<Index> receive;  ///< local ghost cells owned by `rank`
};

struct MeshPartition {
    const Communicator* communicator = nullptr;
    Index nOwnedCells = 0;
    Index nGlobalCells = 0;
    Index nGlobalFaces = 0;
    std::vector<Index> globalCell;  ///< global cell of every local cell
    std::vector<Index> globalFace;  ///< global face of every local face (-1: a face of the halo patch)
    std::vector<bool> faceFlipped;  ///< the local face points the other way (its owner is the global neighbour)
    std::vector<HaloNeighbour> neighbours;  ///< by increasing rank
};

/// Name of the patch of the ghost layer's outer faces.
inline constexpr const char* haloPatchName = "halo";

}  // namespace numels::parallel
