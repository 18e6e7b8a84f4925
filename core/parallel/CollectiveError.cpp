#include "parallel/CollectiveError.hpp"

#include <cstdint>

namespace numels::parallel {

std::string firstMessage(const Communicator& comm, const std::string& local) {
    if (!comm.parallel()) return local;
    // Which rank speaks: the lowest with something to say (min over ranks).
    const double speaker = comm.min(local.empty() ? double(comm.size()) : double(comm.rank()));
    if (speaker >= comm.size()) return "";
    const int root = static_cast<int>(speaker);
    std::uint64_t length = comm.rank() == root ? local.size() : 0;
    comm.broadcast(std::as_writable_bytes(std::span<std::uint64_t>(&length, 1)), root);
    std::string message = comm.rank() == root ? local : std::string(length, '\0');
    comm.broadcast(std::as_writable_bytes(std::span<char>(message.data(), message.size())), root);
    return message;
}

}  // namespace numels::parallel
