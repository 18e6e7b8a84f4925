#include "FieldSampler.hpp"

#include "OwnedPointCells.hpp"
#include "dictionary/Suggest.hpp"
#include "fields/CellField.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"

#include <algorithm>

namespace numels::functions {

FieldSampler::FieldSampler(const mesh::PolyMesh& mesh, const fields::FieldStore& store,
                           std::vector<std::string> fieldNames, std::vector<Vec3> points, const Dict& where)
    : mesh_(mesh), store_(store), fields_(std::move(fieldNames)), points_(std::move(points)) {
    const std::string interpolation = where.has("interpolation") ? where.get<std::string>("interpolation") : "limited";
    interpolation_ = interpolation == "cell"     ? Interpolation::cell
                     : interpolation == "linear" ? Interpolation::linear
                                                 : Interpolation::limited;
    const auto known = store.cellFieldNames();
    for (const auto& f : fields_)
        if (!store.hasScalar(f) && !store.hasVector(f))
            where.fail("this run has no field \"" + f + "\";" + dictionary::didYouMean(f, known) +
                           "\n  fields of this run: " + dictionary::joinNames(known),
                       "fields");
    const PointCells located = locatePoints(mesh, points_);
    for (std::size_t i = 0; i < points_.size(); ++i)
        if (!located.inMesh[i])
            where.fail("point " + std::to_string(i) + " (" + std::to_string(points_[i].x()) + ", " +
                       std::to_string(points_[i].y()) + ", " + std::to_string(points_[i].z()) +
                       ") is outside the mesh");
    cells_ = located.cell;
}

std::vector<std::string> FieldSampler::columns() const {
    std::vector<std::string> out;
    for (const auto& f : fields_) {
        if (store_.hasVector(f))
            for (const char* k : {"_x", "_y", "_z"}) out.push_back(f + k);
        else
            out.push_back(f);
    }
    return out;
}

void FieldSampler::declare(ParamSpec& spec) {
    spec.choice("interpolation", {"cell", "linear", "limited"}, "limited",
                "cell value; linear: with the cell gradient; limited: linear within the neighbouring cells' range");
}

// One field component at point i: `value(c)` of a cell, `faceValue(f)` of a boundary face.
template <class Value, class FaceValue>
double FieldSampler::at(std::size_t point, Value value, FaceValue faceValue) const {
    const Index c = cells_[point];
    const double own = value(c);
    if (interpolation_ == Interpolation::cell) return own;
    const auto& g = mesh_.geometry();
    const auto& owner = mesh_.owner();
    const auto& neighbour = mesh_.neighbour();
    Vec3 grad = Vec3::Zero();
    double lo = own, hi = own;
    for (Index f : mesh_.cellFaces()[c]) {
        const double sign = owner[f] == c ? 1.0 : -1.0;
        if (f < mesh_.nInternalFaces()) {
            const double phiO = value(owner[f]), phiN = value(neighbour[f]);
            grad += sign * (g.w[f] * phiO + (1.0 - g.w[f]) * phiN) * g.Sf[f];
            const double other = owner[f] == c ? phiN : phiO;
            lo = std::min(lo, other);
            hi = std::max(hi, other);
        } else {
            grad += faceValue(f) * g.Sf[f];
        }
    }
    const double linear = own + (grad / g.V[c]).dot(points_[point] - g.C[c]);
    return interpolation_ == Interpolation::linear ? linear : std::clamp(linear, lo, hi);
}

std::vector<std::vector<double>> FieldSampler::sample() const {
    // A point another rank holds reads -0.0 here: added to the holder's value
    // it leaves every value as it is, a zero's sign and a NaN too.
    auto sampled = [&](std::size_t i, auto value, auto faceValue) {
        return cells_[i] >= 0 ? at(i, value, faceValue) : -0.0;
    };
    std::vector<std::vector<double>> values(points_.size());
    for (const auto& name : fields_) {
        if (store_.hasVector(name)) {
            const auto& U = store_.vector(name);
            for (int k = 0; k < 3; ++k)
                for (std::size_t i = 0; i < points_.size(); ++i)
                    values[i].push_back(sampled(i, [&](Index c) { return U[c][k]; },
                                                [&](Index f) { return U.boundaryFaceValue(f)[k]; }));
        } else {
            const auto& s = store_.scalar(name);
            for (std::size_t i = 0; i < points_.size(); ++i)
                values[i].push_back(
                    sampled(i, [&](Index c) { return s[c]; }, [&](Index f) { return s.boundaryFaceValue(f); }));
        }
    }
    const auto& comm = mesh_.communicator();
    if (!comm.parallel()) return values;
    std::vector<double> all;
    for (const auto& v : values) all.insert(all.end(), v.begin(), v.end());
    comm.sum(all);
    auto next = all.begin();
    for (auto& v : values)
        for (double& x : v) x = *next++;
    return values;
}

}  // namespace numels::functions
