#include "InterfaceHeight.hpp"

#include "Probes.hpp"
#include "ScalarFieldKey.hpp"
#include "fields/CellField.hpp"
#include "fields/FieldStore.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"
#include "registry/Registrar.hpp"

#include <limits>

namespace numels::functions {

ParamSpec InterfaceHeight::parameters() {
    ParamSpec s = algorithm::functionParameters();
    s.required("points", ParamType::any, "m", "gauge positions [[x, y, z], ...]: the vertical lines through them")
        .optional("field", ParamType::string, "alpha", "", "the volume fraction integrated")
        .optional("direction", ParamType::vector, "",
                  "up, the direction of the lines (default: against gravity; required without it)");
    return s;
}

InterfaceHeight::InterfaceHeight(const algorithm::FunctionContext& context, const Dict& dict)
    : communicator_(context.mesh.communicator()), store_(context.fields),
      field_(scalarFieldKey(context.fields, dict, "field")),
      file_(context.outputDir / "history" / (dict.get<std::string>("name") + ".csv")),
      resumeAfter_(context.resumeAfter) {
    Vec3 up;
    if (dict.has("direction")) {
        up = dict.get<Vec3>("direction");
        if (up.norm() == 0) dict.fail("expected a non-zero direction", "direction");
    } else {
        if (!store_.hasGravity())
            dict.fail("this run has no gravity, so the gauges need \"direction\": the up direction of their lines",
                      "direction");
        up = -store_.gravity("interfaceHeight").g;
        if (up.norm() == 0) dict.fail("gravity is zero, so the gauges need \"direction\": the up direction of their lines");
    }
    up.normalize();
    const auto points = readPoints(dict, "points");
    // Each rank's part of every line first, then whether and where the whole mesh has it.
    std::vector<double> lowest;
    std::vector<double> hits;
    for (const Vec3& x : points) {
        gauges_.push_back(crossCells(context.mesh, x, up));
        lowest.push_back(gauges_.back().hitsMesh ? gauges_.back().lowest : std::numeric_limits<double>::infinity());
        hits.push_back(gauges_.back().hitsMesh ? 1.0 : 0.0);
    }
    communicator_.min(lowest);
    communicator_.max(hits);
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (hits[i] == 0)
            dict.fail("the vertical line through point " + std::to_string(i) + " (" + std::to_string(points[i].x()) +
                          ", " + std::to_string(points[i].y()) + ", " + std::to_string(points[i].z()) +
                          ") misses the mesh",
                      "points");
        bottom_.push_back(up.dot(points[i]) + lowest[i]);
    }
}

void InterfaceHeight::execute(double time, bool) {
    if (!history_) {  // opened on first use, so that `numels check` writes nothing
        std::vector<std::string> columns{"t [s]"};
        for (std::size_t i = 0; i < gauges_.size(); ++i) columns.push_back("h@" + std::to_string(i) + " [m]");
        history_ = std::make_unique<MasterHistory>(communicator_, file_, columns, resumeAfter_);
    }
    const auto& alpha = store_.scalar(field_);
    std::vector<double> water(gauges_.size(), 0.0);
    for (std::size_t i = 0; i < gauges_.size(); ++i)
        for (const auto& piece : gauges_[i].pieces) water[i] += alpha[piece.cell] * piece.length;
    communicator_.sum(water);
    std::vector<double> row{time};
    for (std::size_t i = 0; i < gauges_.size(); ++i) row.push_back(bottom_[i] + water[i]);
    history_->row(row);
}

namespace {
const registry::Registrar<algorithm::FunctionObject, InterfaceHeight> registerInterfaceHeight{
    "interfaceHeight", "free-surface elevation at wave gauges, from alpha along vertical lines, every step "
                       "(output/history/<name>.csv)",
    InterfaceHeight::parameters()};
}

}  // namespace numels::functions
