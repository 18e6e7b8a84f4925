#pragma once
// The case's wave (case.json "wave"), made from the inertial gravity and the
// still-water level, and checked against the mesh: a wave deeper than the
// domain below the still-water level is an input error.
//   auto wave = makeCaseWave(caseDict, gravity, mesh);   // null without a "wave" section
#include "Export.hpp"
#include "dictionary/Dict.hpp"
#include "fields/FieldStore.hpp"
#include "waves/Wave.hpp"

#include <memory>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::waves {

NUMELS_API std::unique_ptr<Wave> makeCaseWave(const Dict& caseDict, const fields::Gravity& inertialGravity,
                                              const mesh::PolyMesh& mesh);

}  // namespace numels::waves
