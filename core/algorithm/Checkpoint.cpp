#include "algorithm/Checkpoint.hpp"

#include "InputError.hpp"
#include "io/AtomicFile.hpp"

#include <cstdint>
#include <fstream>

namespace numels::algorithm {

namespace {
constexpr const char* magic = "numels checkpoint 1\n";
}

void writeCheckpoint(const std::filesystem::path& dir, const CheckpointHeader& header, const SavedState& state) {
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
    state.write(out);
    file.commit();
}

CheckpointHeader readCheckpoint(const std::filesystem::path& dir, const std::string& model, long nCells, long nFaces,
                                SavedState& state) {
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
        state.read(in, source);
        return h;
    } catch (const nlohmann::json::exception& e) {
        throw InputError(source + ": corrupt header: " + e.what());
    }
}

}  // namespace numels::algorithm
