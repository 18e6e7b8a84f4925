#pragma once
// Plugin family `communicator`: the one object every reduction and every
// exchange between processes goes through (DESIGN.md §8). `serial` (in the
// core) is the default: one process, every reduction the identity. `mpi`
// (plugins/parallel, the only part of numels that links MPI) is chosen when the
// program was started by an MPI launcher:
//   mpirun -np 4 numels run CASE
// so the serial binary needs no MPI at run time and the command is unchanged.
//
//   const auto& comm = mesh.communicator();
//   const double courant = comm.max(localCourant);
//   comm.sum(residualSums);                       // in place, every rank gets the total
//
// Every call is collective: every rank calls it, in the same order.
#include "Export.hpp"
#include "dictionary/Dict.hpp"
#include "registry/Registry.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace numels::parallel {

struct CommunicatorContext {};

/// One point-to-point transfer of a halo exchange: `send` goes to `rank`,
/// `receive` is filled from it (both sizes agreed by the two ranks).
struct Transfer {
    int rank = 0;
    std::span<const double> send;
    std::span<double> receive;
};

class NUMELS_API Communicator {
public:
    using Context = CommunicatorContext;
    static constexpr std::string_view family = "communicator";
    static constexpr std::string_view familyDescription =
        "how processes exchange data (chosen by how numels was started)";

    Communicator() = default;
    virtual ~Communicator() = default;
    Communicator(const Communicator&) = delete;
    Communicator& operator=(const Communicator&) = delete;

    virtual int rank() const = 0;
    virtual int size() const = 0;
    bool parallel() const { return size() > 1; }
    bool master() const { return rank() == 0; }

    /// Element-wise sums, maxima and minima over the ranks, in place.
    virtual void sum(std::span<double> values) const = 0;
    virtual void sum(std::span<std::int64_t> values) const = 0;
    virtual void max(std::span<double> values) const = 0;
    virtual void min(std::span<double> values) const = 0;

    double sum(double value) const;
    std::int64_t sum(std::int64_t value) const;
    double max(double value) const;
    double min(double value) const;
    /// True on every rank if it is true on any.
    bool any(bool value) const;

    /// Every transfer posted at once, then all completed.
    virtual void exchange(std::span<const Transfer> transfers) const = 0;

    /// The bytes of every rank, concatenated in rank order, on `root` (empty
    /// elsewhere); `counts` (root only) gets each rank's byte count.
    virtual void gather(std::span<const std::byte> local, std::vector<std::byte>& all, std::vector<std::size_t>& counts,
                        int root) const = 0;
    /// `bytes` of `root` copied to every rank (same size everywhere).
    virtual void broadcast(std::span<std::byte> bytes, int root) const = 0;
    virtual void barrier() const = 0;

    /// The MPI communicator (an MPI_Comm*) for libraries that need one
    /// (hypre), or nullptr for the serial one.
    virtual const void* native() const { return nullptr; }

    /// Typed gather of values (e.g. doubles or Index) to `root`, in rank order.
    template <class T> std::vector<T> gatherValues(std::span<const T> local, int root = 0) const {
        std::vector<std::byte> all;
        std::vector<std::size_t> counts;
        gather(std::as_bytes(local), all, counts, root);
        std::vector<T> values(all.size() / sizeof(T));
        if (!all.empty()) std::memcpy(values.data(), all.data(), all.size());
        return values;
    }
};

/// The communicator of this process: `mpi` if an MPI launcher started it
/// (it sets OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK), `serial` otherwise.
/// Made at the first call, after the plugins are loaded; an MPI launch without
/// the mpi plugin is a RunError.
NUMELS_API const Communicator& world();
/// The communicator of one process, for tests and for serial parts of a run.
NUMELS_API const Communicator& serial();
/// True if an MPI launcher started this process.
NUMELS_API bool launchedByMpi();

}  // namespace numels::parallel

extern template class numels::registry::Registry<numels::parallel::Communicator>;
