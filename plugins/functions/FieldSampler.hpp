#pragma once
// Values of named cell fields at points, shared by probes and lineSample, by
// the function's "interpolation":
//   cell     the value of the containing cell;
//   linear   corrected to the point with the cell's Gauss gradient,
//            phi_C + grad phi_C . (x - C): second order;
//   limited  (default) linear, clipped to the range of the cell and its face
//            neighbours, so a bounded field (alpha) reads no 1.19 beside a
//            cell of 0.999; still second order where the field is smooth.
// The gradient is computed in the sampled cells only. Columns are per
// component for vectors (U_x, U_y, U_z). On a distributed run the rank that
// owns a point's cell (OwnedPointCells.hpp) samples it and every rank gets
// its value; construction and sample() are collective there.
#include "fields/FieldStore.hpp"
#include "dictionary/Dict.hpp"
#include "mesh/PolyMesh.hpp"

#include <string>
#include <vector>

namespace numels::functions {

class FieldSampler {
public:
    /// Checks the field names (listing the run's fields) and locates the points
    /// (a point outside the mesh is an error naming it).
    FieldSampler(const mesh::PolyMesh& mesh, const fields::FieldStore& store, std::vector<std::string> fieldNames,
                 std::vector<Vec3> points, const Dict& where);

    /// Column names: field or field_x/_y/_z, then `suffix(i)` for point i.
    std::vector<std::string> columns() const;
    /// Values per point: for each field, 1 or 3 components; on every rank.
    std::vector<std::vector<double>> sample() const;
    const std::vector<Vec3>& points() const { return points_; }
    /// The "interpolation" key, for the functions' parameter specs.
    static void declare(ParamSpec& spec);

private:
    enum class Interpolation { cell, linear, limited };
    template <class Value, class FaceValue> double at(std::size_t point, Value value, FaceValue faceValue) const;

    const mesh::PolyMesh& mesh_;
    const fields::FieldStore& store_;
    std::vector<std::string> fields_;
    std::vector<Vec3> points_;
    std::vector<Index> cells_;  ///< per point: its cell, or -1 where another rank samples it
    Interpolation interpolation_;
};

}  // namespace numels::functions
