#include "Probes.hpp"

#include "registry/Registrar.hpp"

namespace numels::functions {

std::vector<Vec3> readPoints(const Dict& dict, const std::string& key) {
    std::vector<Vec3> points;
    const Dict list = dict.sub(key);
    if (!list.isArray() || list.size() == 0) dict.fail("expected a non-empty list of points [[x, y, z], ...]", key);
    for (std::size_t i = 0; i < list.size(); ++i) points.push_back(list.at(i).as<Vec3>());
    return points;
}

ParamSpec Probes::parameters() {
    ParamSpec s = algorithm::functionParameters();
    s.required("fields", ParamType::stringList, "", "fields to sample")
        .required("points", ParamType::any, "m", "list of points [[x, y, z], ...]");
    FieldSampler::declare(s);
    return s;
}

Probes::Probes(const algorithm::FunctionContext& context, const Dict& dict)
    : sampler_(context.mesh, context.fields, dict.get<std::vector<std::string>>("fields"), readPoints(dict, "points"),
               dict),
      file_(context.outputDir / "history" / (dict.get<std::string>("name") + ".csv")),
      resumeAfter_(context.resumeAfter), communicator_(context.mesh.communicator()) {}

void Probes::execute(double time, bool) {
    if (!history_) {  // opened on first use, so that `numels check` writes nothing
        std::vector<std::string> columns{"t [s]"};
        const auto names = sampler_.columns();
        for (std::size_t i = 0; i < sampler_.points().size(); ++i)
            for (const auto& n : names) columns.push_back(n + "@" + std::to_string(i));
        history_ = std::make_unique<MasterHistory>(communicator_, file_, columns, resumeAfter_);
    }
    std::vector<double> row{time};
    for (const auto& values : sampler_.sample()) row.insert(row.end(), values.begin(), values.end());
    history_->row(row);
}

namespace {
const registry::Registrar<algorithm::FunctionObject, Probes> registerProbes{
    "probes", "field values at points, every step (output/history/<name>.csv)", Probes::parameters()};
}

}  // namespace numels::functions
