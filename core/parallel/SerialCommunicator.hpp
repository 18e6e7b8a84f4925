#pragma once
// communicator `serial`: one process. Reductions return their input, a gather
// is a copy, and a halo exchange may only talk to rank 0 itself (a periodic
// pair inside one process never needs one).
#include "parallel/Communicator.hpp"

namespace numels::parallel {

class NUMELS_API SerialCommunicator : public Communicator {
public:
    SerialCommunicator() = default;
    SerialCommunicator(const CommunicatorContext&, const Dict&) {}
    static ParamSpec parameters() { return {}; }

    int rank() const override { return 0; }
    int size() const override { return 1; }
    void sum(std::span<double>) const override {}
    void sum(std::span<std::int64_t>) const override {}
    void max(std::span<double>) const override {}
    void min(std::span<double>) const override {}
    void exchange(std::span<const Transfer> transfers) const override;
    void gather(std::span<const std::byte> local, std::vector<std::byte>& all, std::vector<std::size_t>& counts,
                int root) const override;
    void broadcast(std::span<std::byte>, int) const override {}
    void barrier() const override {}
};

}  // namespace numels::parallel
