#include "InterfaceFront.hpp"

#include "ScalarFieldKey.hpp"
#include "fields/CellField.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"
#include "registry/Registrar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace numels::functions {

ParamSpec InterfaceFront::parameters() {
    ParamSpec s = algorithm::functionParameters();
    s.optional("field", ParamType::string, "alpha", "", "the volume fraction")
        .optional("direction", ParamType::vector, nlohmann::json::array({1, 0, 0}), "", "the direction the front advances in")
        .optional("threshold", ParamType::number, 0.5, "", "alpha at the front")
        .optional("bandPoint", ParamType::vector, "m", "a point of the plane the search is limited to (with bandNormal, bandHalfWidth)")
        .optional("bandNormal", ParamType::vector, "", "normal of that plane")
        .optional("bandHalfWidth", ParamType::number, "m", "cells whose centre is at most this far from the plane are searched");
    return s;
}

InterfaceFront::InterfaceFront(const algorithm::FunctionContext& context, const Dict& dict)
    : mesh_(context.mesh), store_(context.fields), field_(scalarFieldKey(context.fields, dict, "field")),
      direction_(dict.get<Vec3>("direction")), threshold_(dict.get<double>("threshold")),
      file_(context.outputDir / "history" / (dict.get<std::string>("name") + ".csv")),
      resumeAfter_(context.resumeAfter) {
    if (direction_.norm() == 0) dict.fail("expected a non-zero direction", "direction");
    direction_.normalize();
    const auto& g = mesh_.geometry();
    const auto& comm = mesh_.communicator();
    const bool band = dict.has("bandPoint") || dict.has("bandNormal") || dict.has("bandHalfWidth");
    for (const char* key : {"bandPoint", "bandNormal", "bandHalfWidth"})
        if (band && !dict.has(key))
            dict.fail(std::string("a band needs all of bandPoint, bandNormal and bandHalfWidth; \"") + key +
                          "\" is missing",
                      key);
    if (band) {
        const Vec3 point = dict.get<Vec3>("bandPoint");
        Vec3 normal = dict.get<Vec3>("bandNormal");
        const double halfWidth = dict.get<double>("bandHalfWidth");
        if (normal.norm() == 0) dict.fail("expected a non-zero normal", "bandNormal");
        if (!(halfWidth >= 0)) dict.fail("expected a half-width >= 0", "bandHalfWidth");
        normal.normalize();
        for (Index c = 0; c < mesh_.nOwnedCells(); ++c)
            if (std::abs((g.C[c] - point).dot(normal)) <= halfWidth) cells_.push_back(c);
        if (comm.sum(static_cast<std::int64_t>(cells_.size())) == 0)
            dict.fail("no cell centre lies within the band", "bandHalfWidth");
    } else {
        for (Index c = 0; c < mesh_.nOwnedCells(); ++c) cells_.push_back(c);
    }
    // Of faces that face direction equally, the first of the whole mesh's
    // order, as a serial run finds them; a local mesh numbers faces its own way.
    const auto* partition = mesh_.partition();
    auto globalFace = [&](Index f) { return partition ? partition->globalFace[f] : f; };
    aheadFace_.assign(mesh_.nCells(), -1);
    std::vector<double> facing(mesh_.nCells(), -std::numeric_limits<double>::infinity());
    auto offer = [&](Index c, Index f, double along) {
        if (along > facing[c] || (along == facing[c] && globalFace(f) < globalFace(aheadFace_[c]))) {
            facing[c] = along;
            aheadFace_[c] = f;
        }
    };
    for (Index f = 0; f < mesh_.nFaces(); ++f) {
        const double along = g.Sf[f].dot(direction_) / g.magSf[f];  // out of the owner
        offer(mesh_.owner()[f], f, along);
        if (f < mesh_.nInternalFaces()) offer(mesh_.neighbour()[f], f, -along);
    }
}

double InterfaceFront::reach(const fields::CellField<double>& alpha, Index c) const {
    const auto& g = mesh_.geometry();
    const double s = direction_.dot(g.C[c]);
    // The value ahead: the neighbour's centre, or the boundary face's.
    const Index f = aheadFace_[c];
    double sAhead, alphaAhead;
    if (f < mesh_.nInternalFaces()) {
        const bool owner = mesh_.owner()[f] == c;
        // d, not the neighbour's centre: across a cyclic face the neighbour lies one period away.
        sAhead = s + direction_.dot(owner ? Vec3(g.d[f]) : Vec3(-g.d[f]));
        alphaAhead = alpha[owner ? mesh_.neighbour()[f] : mesh_.owner()[f]];
    } else {
        sAhead = direction_.dot(g.Cf[f]);
        alphaAhead = alpha.boundaryFaceValue(f);
    }
    if (!(alphaAhead < threshold_) || !(sAhead > s)) return s;
    return s + (alpha[c] - threshold_) / (alpha[c] - alphaAhead) * (sAhead - s);
}

double InterfaceFront::front() const {
    const auto& alpha = store_.scalar(field_);
    // Every cell at or above the threshold, not only the furthest centre: of
    // two rows ending in the same column, the one with more water ahead reaches further.
    double furthest = -std::numeric_limits<double>::infinity();
    for (Index c : cells_)
        if (alpha[c] >= threshold_) furthest = std::max(furthest, reach(alpha, c));
    furthest = mesh_.communicator().max(furthest);
    return std::isfinite(furthest) ? furthest : std::numeric_limits<double>::quiet_NaN();
}

void InterfaceFront::execute(double time, bool) {
    if (!history_)  // opened on first use, so that `numels check` writes nothing
        history_ = std::make_unique<MasterHistory>(mesh_.communicator(), file_,
                                                   std::vector<std::string>{"t [s]", "front [m]"}, resumeAfter_);
    history_->row({time, front()});
}

namespace {
const registry::Registrar<algorithm::FunctionObject, InterfaceFront> registerInterfaceFront{
    "interfaceFront", "how far phase 1 reaches along a direction (a dam break's surge front), every step "
                      "(output/history/<name>.csv)",
    InterfaceFront::parameters()};
}

}  // namespace numels::functions
