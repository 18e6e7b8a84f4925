#pragma once
// communicator `mpi`: the processes an MPI launcher started (MPI_COMM_WORLD).
// Chosen by parallel::world() when the environment says so; MPI is
// initialised here (MPI_THREAD_FUNNELED: threads inside a rank never call MPI)
// and finalised when the process ends, unless another library did it first.
// Halo exchanges are non-blocking sends and receives completed together.
//   mpirun -np 4 numels run CASE
#include "parallel/Communicator.hpp"

namespace numels::parallel {

class MpiCommunicator : public Communicator {
public:
    MpiCommunicator(const CommunicatorContext& context, const Dict& dict);
    ~MpiCommunicator() override;
    static ParamSpec parameters() { return {}; }

    int rank() const override { return rank_; }
    int size() const override { return size_; }
    void sum(std::span<double> values) const override;
    void sum(std::span<std::int64_t> values) const override;
    void max(std::span<double> values) const override;
    void min(std::span<double> values) const override;
    void exchange(std::span<const Transfer> transfers) const override;
    void gather(std::span<const std::byte> local, std::vector<std::byte>& all, std::vector<std::size_t>& counts,
                int root) const override;
    void broadcast(std::span<std::byte> bytes, int root) const override;
    void barrier() const override;
    const void* native() const override;

private:
    int rank_ = 0;
    int size_ = 1;
    bool finalise_ = false;  ///< we initialised MPI, so we finalise it
};

}  // namespace numels::parallel
