#pragma once
// Where a zone is and how strongly it acts: the cells whose centres lie past
// the plane through `from` normal to `to - from`, with the coordinate
//   xi = (x - from) . (to - from) / |to - from|^2,
// 0 at `from` and 1 at `to` (clamped to 1 beyond), in mesh coordinates, so a
// zone at the outlet of a domain that moves with a ship moves with it. The
// weight w(xi) rises from 0 to 1 by the named blending:
//   exponential  (e^{xi^n} - 1) / (e - 1), n = "exponent" (Jacobsen, Fuhrman & Fredsoe 2012: 3.5)
//   sine         sin^2(pi xi / 2)
//   linear       xi
// A zone that holds no cell of the mesh is an input error.
#include "Export.hpp"
#include "Types.hpp"
#include "dictionary/Dict.hpp"

#include <string>
#include <vector>

namespace numels::mesh {
class PolyMesh;
}

namespace numels::waves {

class NUMELS_API ZoneExtent {
public:
    /// Declares from, to, blending and exponent (its default given).
    static void declare(ParamSpec& spec, const std::string& defaultBlending, double defaultExponent);
    ZoneExtent(const mesh::PolyMesh& mesh, const Dict& dict, const std::string& zoneName);

    /// The zone's cells (owned and halo) and their weights w(xi).
    const std::vector<Index>& cells() const { return cells_; }
    const std::vector<double>& weights() const { return weights_; }
    /// The weight at xi, as the blending gives it.
    double weight(double xi) const;

private:
    std::string blending_;
    double exponent_;
    std::vector<Index> cells_;
    std::vector<double> weights_;
};

}  // namespace numels::waves
