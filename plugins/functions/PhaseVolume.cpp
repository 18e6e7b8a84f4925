#include "PhaseVolume.hpp"

#include "ScalarFieldKey.hpp"
#include "fields/CellField.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"
#include "registry/Registrar.hpp"

#include <cstdlib>
#include <fstream>
#include <limits>

namespace numels::functions {

ParamSpec PhaseVolume::parameters() {
    ParamSpec s = algorithm::functionParameters();
    s.optional("field", ParamType::string, "alpha", "", "the volume fraction summed");
    return s;
}

PhaseVolume::PhaseVolume(const algorithm::FunctionContext& context, const Dict& dict)
    : mesh_(context.mesh), store_(context.fields), field_(scalarFieldKey(context.fields, dict, "field")),
      file_(context.outputDir / "history" / (dict.get<std::string>("name") + ".csv")),
      resumeAfter_(context.resumeAfter) {}

std::optional<double> PhaseVolume::resumedFirstVolume() const {
    std::ifstream in(file_);
    std::string header, row;
    if (!std::getline(in, header) || !std::getline(in, row)) return std::nullopt;
    const auto comma = row.find(',');
    if (comma == std::string::npos) return std::nullopt;
    return std::strtod(row.c_str() + comma + 1, nullptr);
}

void PhaseVolume::execute(double time, bool) {
    const auto& alpha = store_.scalar(field_);
    const auto& V = mesh_.geometry().V;
    const auto& comm = mesh_.communicator();
    double volume = 0;
    for (Index c = 0; c < mesh_.nOwnedCells(); ++c) volume += alpha[c] * V[c];
    volume = comm.sum(volume);
    if (!history_) {  // opened on first use, so that `numels check` writes nothing
        history_ = std::make_unique<MasterHistory>(
            comm, file_, std::vector<std::string>{"t [s]", field_ + " volume [m3]", "relative change"}, resumeAfter_);
        // Only rank 0's row is written, so only rank 0 reads the file it resumes.
        const auto resumed = resumeAfter_ && comm.master() ? resumedFirstVolume() : std::nullopt;
        firstVolume_ = resumed ? *resumed : volume;
    }
    const double change =
        firstVolume_ != 0 ? (volume - firstVolume_) / firstVolume_ : std::numeric_limits<double>::quiet_NaN();
    history_->row({time, volume, change});
}

namespace {
const registry::Registrar<algorithm::FunctionObject, PhaseVolume> registerPhaseVolume{
    "phaseVolume", "volume of phase 1, sum(alpha V), and its relative change, every step (output/history/<name>.csv)",
    PhaseVolume::parameters()};
}

}  // namespace numels::functions
