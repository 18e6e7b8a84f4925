#include "parallel/SerialCommunicator.hpp"

#include "InputError.hpp"
#include "registry/Registrar.hpp"

#include <algorithm>
#include <string>

namespace numels::parallel {

void SerialCommunicator::exchange(std::span<const Transfer> transfers) const {
    for (const Transfer& t : transfers) {
        if (t.rank != 0 || t.send.size() != t.receive.size())
            throw RunError("serial communicator: a transfer to rank " + std::to_string(t.rank) + " of " +
                           std::to_string(t.send.size()) + " values into " + std::to_string(t.receive.size()));
        std::copy(t.send.begin(), t.send.end(), t.receive.begin());
    }
}

void SerialCommunicator::gather(std::span<const std::byte> local, std::vector<std::byte>& all,
                                std::vector<std::size_t>& counts, int) const {
    all.assign(local.begin(), local.end());
    counts.assign(1, local.size());
}

namespace {
const registry::Registrar<Communicator, SerialCommunicator> registerSerial{
    "serial", "one process (the default; no MPI)", SerialCommunicator::parameters()};
}

}  // namespace numels::parallel
