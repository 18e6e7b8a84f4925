#pragma once
// interfaceFront: how far phase 1 reaches along a direction, every step:
// the surge front Z of a dam break, s = direction . x [m]. Each cell with
// alpha >= threshold (optionally only those whose centre lies within
// bandHalfWidth of a plane, e.g. the cells on a tank's floor) reaches to
// where alpha, interpolated linearly from its centre to the centre of its
// neighbour across the face that faces `direction` most (or to that face's
// boundary value), falls to the threshold, or to its own centre if the
// neighbour is not below it; the front is the furthest reach. Precision:
// the cell centres alone would give the front to a cell size; the
// interpolation is exact where alpha is linear across the two cells, and
// for a sharp step in exact volume fractions it lies within 0.086 of a cell
// of the step. Not a number when no cell reaches the threshold. Positions
// are the mesh's own (as probes use). One row a step in
// output/history/<name>.csv: "t [s]", "front [m]". On a distributed run
// each rank searches its owned cells (their neighbours ahead are there as
// ghosts), the furthest reach is the ranks' maximum, rank 0 writes the file.
//   {"type": "interfaceFront", "name": "surge", "bandPoint": [0, 0, 0], "bandNormal": [0, 1, 0],
//    "bandHalfWidth": 0.01}
#include "MasterHistory.hpp"
#include "Types.hpp"
#include "algorithm/FunctionObject.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace numels::fields {
template <class T> class CellField;
}

namespace numels::functions {

class InterfaceFront : public algorithm::FunctionObject {
public:
    InterfaceFront(const algorithm::FunctionContext& context, const Dict& dict);
    static ParamSpec parameters();
    void execute(double time, bool writeTime) override;

private:
    /// The front position s [m] of the current field (NaN if no cell reaches the threshold).
    double front() const;
    /// How far along direction the water of cell c reaches [m].
    double reach(const fields::CellField<double>& alpha, Index c) const;

    const mesh::PolyMesh& mesh_;
    const fields::FieldStore& store_;
    std::string field_;
    Vec3 direction_;
    double threshold_;
    std::vector<Index> cells_;      ///< the owned cells searched (all, or those in the band)
    std::vector<Index> aheadFace_;  ///< per cell of the local mesh: its face that faces direction most
    std::filesystem::path file_;
    std::optional<double> resumeAfter_;
    std::unique_ptr<MasterHistory> history_;
};

}  // namespace numels::functions
