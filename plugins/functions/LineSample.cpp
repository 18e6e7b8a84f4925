#include "LineSample.hpp"

#include "OnMaster.hpp"
#include "parallel/Communicator.hpp"
#include "registry/Registrar.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iomanip>

namespace numels::functions {

ParamSpec LineSample::parameters() {
    ParamSpec s = algorithm::functionParameters();
    s.required("fields", ParamType::stringList, "", "fields to sample")
        .required("start", ParamType::vector, "m", "first point of the line")
        .required("end", ParamType::vector, "m", "last point of the line")
        .optional("nPoints", ParamType::integer, 100, "", "number of points, ends included");
    FieldSampler::declare(s);
    return s;
}

LineSample::LineSample(const algorithm::FunctionContext& context, const Dict& dict)
    : name_(dict.get<std::string>("name")), folder_(context.outputDir / name_), start_(dict.get<Vec3>("start")),
      communicator_(context.mesh.communicator()) {
    const Vec3 end = dict.get<Vec3>("end");
    const int n = dict.get<int>("nPoints");
    if (n < 2) dict.fail("expected at least 2 points", "nPoints");
    // The ends sit a hair inside the line so that points on a wall fall in its cell.
    std::vector<Vec3> points;
    for (int i = 0; i < n; ++i) {
        const double s = std::clamp(static_cast<double>(i) / (n - 1), 1e-9, 1.0 - 1e-9);
        points.push_back(start_ + s * (end - start_));
    }
    sampler_ = std::make_unique<FieldSampler>(context.mesh, context.fields, dict.get<std::vector<std::string>>("fields"),
                                              std::move(points), dict);
}

void LineSample::execute(double time, bool writeTime) {
    if (!writeTime) return;
    const auto values = sampler_->sample();
    onMaster(communicator_, [&] {
        std::filesystem::create_directories(folder_);
        char stamp[64];
        std::snprintf(stamp, sizeof(stamp), "%.6g", time);
        std::ofstream out(folder_ / (name_ + "_" + stamp + ".csv"));
        out << "distance [m],x [m],y [m],z [m]";
        for (const auto& c : sampler_->columns()) out << ',' << c;
        out << '\n' << std::setprecision(10);
        for (std::size_t i = 0; i < values.size(); ++i) {
            const Vec3& x = sampler_->points()[i];
            out << (x - start_).norm() << ',' << x.x() << ',' << x.y() << ',' << x.z();
            for (double v : values[i]) out << ',' << v;
            out << '\n';
        }
    });
}

namespace {
const registry::Registrar<algorithm::FunctionObject, LineSample> registerLineSample{
    "lineSample", "field values along a line at write times (output/<name>/)", LineSample::parameters()};
}

}  // namespace numels::functions
