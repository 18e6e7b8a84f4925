#include "algorithm/Checkpoint.hpp"

#include "InputError.hpp"
#include "io/AtomicFile.hpp"

#include "parallel/CollectiveError.hpp"
#include "parallel/FieldGather.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <functional>

namespace numels::algorithm {

namespace {
constexpr const char* magic = "numels checkpoint 1\n";
}

namespace {

/// Each array of `state` over the whole mesh (on rank 0; empty elsewhere).
std::vector<std::vector<double>> gatheredArrays(const SavedState& state, const parallel::FieldGather& gather) {
    std::vector<std::vector<double>> out;
    for (const auto& a : state.arrays())
        out.push_back(a.replicated ? std::vector<double>(a.values.begin(), a.values.end())
                      : a.faceFlux ? gather.faces(a.values, true)
                                   : gather.cells(a.values, a.components));
    return out;
}

void writeFile(const std::filesystem::path& dir, const CheckpointHeader& header,
               const std::function<void(std::ostream&)>& writeArrays) {
    std::filesystem::create_directories(dir);
    io::AtomicFile file(dir / "state.bin");
    auto& out = file.stream();
    const std::string text = nlohmann::json{{"model", header.model},
                                            {"nCells", header.nCells},
                                            {"nFaces", header.nFaces},
                                            {"time", header.time},
                                            {"output", header.output}}
                                 .dump();
    out << magic;
    const std::uint64_t length = text.size();
    out.write(reinterpret_cast<const char*>(&length), sizeof(length));
    out.write(text.data(), static_cast<std::streamsize>(length));
    writeArrays(out);
    file.commit();
}

}  // namespace

void writeCheckpoint(const std::filesystem::path& dir, const CheckpointHeader& header, const SavedState& state,
                     const parallel::FieldGather* gather) {
    if (!gather || !gather->distributed()) {
        writeFile(dir, header, [&](std::ostream& out) { state.write(out); });
        return;
    }
    const auto whole = gatheredArrays(state, *gather);
    if (!gather->communicator().master()) return;
    std::vector<std::pair<std::string, std::span<const double>>> named;
    const auto arrays = state.arrays();
    for (std::size_t i = 0; i < arrays.size(); ++i) named.emplace_back(arrays[i].name, whole[i]);
    writeFile(dir, header, [&](std::ostream& out) { SavedState::writeArrays(out, named); });
}

namespace {

/// The header and, through `readArrays`, the arrays of `dir`/state.bin.
CheckpointHeader readFile(const std::filesystem::path& dir, const std::string& model, long nCells, long nFaces,
                          const std::function<void(std::istream&, const std::string&)>& readArrays) {
    const auto path = dir / "state.bin";
    const std::string source = path.string();
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(source + ": no checkpoint to restart from (a run writes one at every write time; "
                                  "run without --restart to start from the initial state)");
    std::string first;
    std::getline(in, first);
    if (first + "\n" != magic) throw InputError(source + ": not a numels checkpoint (first line \"" + first + "\")");
    std::uint64_t length = 0;
    if (!in.read(reinterpret_cast<char*>(&length), sizeof(length)) || length > (1u << 26))
        throw InputError(source + ": truncated or corrupt header");
    std::string text(length, '\0');
    if (!in.read(text.data(), static_cast<std::streamsize>(length))) throw InputError(source + ": truncated header");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
        CheckpointHeader h{j.at("model").get<std::string>(), j.at("nCells").get<long>(), j.at("nFaces").get<long>(),
                           j.at("time"), j.at("output")};
        if (h.model != model)
            throw InputError(source + ": a checkpoint of model \"" + h.model + "\", this case runs \"" + model + "\"");
        if (h.nCells != nCells || h.nFaces != nFaces)
            throw InputError(source + ": a checkpoint of a mesh with " + std::to_string(h.nCells) + " cells and " +
                             std::to_string(h.nFaces) + " faces, this case's has " + std::to_string(nCells) + " and " +
                             std::to_string(nFaces) + " (was the mesh changed?)");
        readArrays(in, source);
        return h;
    } catch (const nlohmann::json::exception& e) {
        throw InputError(source + ": corrupt header: " + e.what());
    }
}

}  // namespace

CheckpointHeader readCheckpoint(const std::filesystem::path& dir, const std::string& model, long nCells, long nFaces,
                                SavedState& state, const parallel::FieldGather* gather) {
    if (!gather || !gather->distributed())
        return readFile(dir, model, nCells, nFaces, [&](std::istream& in, const std::string& source) {
            state.read(in, source);
        });
    // Rank 0 reads the whole-mesh arrays; every rank learns of an error and
    // gets the header, then its part of every array.
    const auto& comm = gather->communicator();
    const auto arrays = state.arrays();
    std::vector<std::vector<double>> whole(arrays.size());
    CheckpointHeader header;
    std::string error, headerText;
    if (comm.master()) {
        try {
            std::vector<std::pair<std::string, std::span<double>>> named;
            for (std::size_t i = 0; i < arrays.size(); ++i) {
                const auto& a = arrays[i];
                whole[i].resize(a.replicated ? a.values.size() : a.faceFlux ? nFaces : nCells * a.components);
                named.emplace_back(a.name, whole[i]);
            }
            header = readFile(dir, model, nCells, nFaces, [&](std::istream& in, const std::string& source) {
                SavedState::readArrays(in, named, source);
            });
            headerText = nlohmann::json{{"time", header.time}, {"output", header.output}}.dump();
        } catch (const InputError& e) {
            error = e.what();
        }
    }
    parallel::throwIfAny<InputError>(comm, error);
    headerText = parallel::firstMessage(comm, headerText);
    const auto j = nlohmann::json::parse(headerText);
    header = {model, nCells, nFaces, j.at("time"), j.at("output")};
    for (std::size_t i = 0; i < arrays.size(); ++i) {
        const auto& a = arrays[i];
        if (a.replicated) {
            whole[i].resize(a.values.size());
            comm.broadcast(std::as_writable_bytes(std::span<double>(whole[i])), 0);
            std::copy(whole[i].begin(), whole[i].end(), a.values.begin());
        } else if (a.faceFlux) gather->scatterFaces(whole[i], a.values, true);
        else gather->scatterCells(whole[i], a.values, a.components);
    }
    return header;
}

}  // namespace numels::algorithm
