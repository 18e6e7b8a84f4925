#include "waves/CaseWave.hpp"

#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"

#include <algorithm>
#include <sstream>

namespace numels::waves {

std::unique_ptr<Wave> makeCaseWave(const Dict& caseDict, const fields::Gravity& gravity, const mesh::PolyMesh& mesh) {
    if (!caseDict.has("wave")) return nullptr;
    const Dict section = caseDict.sub("wave");
    auto wave = registry::Registry<Wave>::instance().create({gravity.g, gravity.referenceLevel}, section);
    // The mesh's lowest point below still water (mesh coordinates are the
    // inertial ones at the start).
    double lowest = 1e300;
    for (const Vec3& p : mesh.points()) lowest = std::min(lowest, wave->heightAboveStillWater(p));
    lowest = mesh.communicator().min(lowest);
    const double domainDepth = -lowest;
    if (wave->depth() > domainDepth * (1 + 1e-6) + 1e-12) {
        std::ostringstream s;
        s << "the wave's depth " << wave->depth() << " m is deeper than the domain: its lowest point is "
          << domainDepth << " m below the still-water level";
        section.fail(s.str(), "depth");
    }
    return wave;
}

}  // namespace numels::waves
