#include "MpiCommunicator.hpp"

#include "InputError.hpp"
#include "registry/Registrar.hpp"

#include <dlfcn.h>
#include <mpi.h>

#include <limits>
#include <string>
#include <vector>

namespace numels::parallel {

namespace {

const MPI_Comm worldComm = MPI_COMM_WORLD;

void check(int code, const char* what) {
    if (code == MPI_SUCCESS) return;
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(code, text, &length);
    throw RunError(std::string("MPI ") + what + " failed: " + std::string(text, static_cast<std::size_t>(length)));
}

void reduce(void* values, std::size_t n, MPI_Datatype type, MPI_Op op) {
    if (n == 0) return;
    if (n > static_cast<std::size_t>(std::numeric_limits<int>::max())) throw RunError("MPI reduction too large");
    check(MPI_Allreduce(MPI_IN_PLACE, values, static_cast<int>(n), type, op, worldComm), "Allreduce");
}

int asCount(std::size_t n) {
    if (n > static_cast<std::size_t>(std::numeric_limits<int>::max())) throw RunError("MPI message too large");
    return static_cast<int>(n);
}

}  // namespace

MpiCommunicator::MpiCommunicator(const CommunicatorContext&, const Dict&) {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
        // The plugin is loaded RTLD_LOCAL; Open MPI's own components need
        // libmpi's symbols global, so promote the library already loaded.
        Dl_info info;
        if (dladdr(reinterpret_cast<void*>(&MPI_Init_thread), &info) != 0 && info.dli_fname != nullptr)
            dlopen(info.dli_fname, RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD);
        int provided = 0;
        check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "Init");
        finalise_ = true;
    }
    MPI_Comm_rank(worldComm, &rank_);
    MPI_Comm_size(worldComm, &size_);
}

MpiCommunicator::~MpiCommunicator() {
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (finalise_ && !finalised) MPI_Finalize();
}

void MpiCommunicator::sum(std::span<double> values) const {
    reduce(values.data(), values.size(), MPI_DOUBLE, MPI_SUM);
}

void MpiCommunicator::sum(std::span<std::int64_t> values) const {
    reduce(values.data(), values.size(), MPI_INT64_T, MPI_SUM);
}

void MpiCommunicator::max(std::span<double> values) const {
    reduce(values.data(), values.size(), MPI_DOUBLE, MPI_MAX);
}

void MpiCommunicator::min(std::span<double> values) const {
    reduce(values.data(), values.size(), MPI_DOUBLE, MPI_MIN);
}

void MpiCommunicator::exchange(std::span<const Transfer> transfers) const {
    std::vector<MPI_Request> requests;
    requests.reserve(2 * transfers.size());
    constexpr int tag = 7;
    for (const Transfer& t : transfers) {
        requests.emplace_back();
        check(MPI_Irecv(t.receive.data(), asCount(t.receive.size()), MPI_DOUBLE, t.rank, tag, worldComm,
                        &requests.back()),
              "Irecv");
    }
    for (const Transfer& t : transfers) {
        requests.emplace_back();
        check(MPI_Isend(t.send.data(), asCount(t.send.size()), MPI_DOUBLE, t.rank, tag, worldComm, &requests.back()),
              "Isend");
    }
    check(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "Waitall");
}

void MpiCommunicator::gather(std::span<const std::byte> local, std::vector<std::byte>& all,
                             std::vector<std::size_t>& counts, int root) const {
    const long long mine = static_cast<long long>(local.size());
    std::vector<long long> sizes(rank_ == root ? size_ : 0);
    check(MPI_Gather(&mine, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, root, worldComm), "Gather");
    std::vector<int> byteCounts, offsets;
    all.clear();
    counts.clear();
    if (rank_ == root) {
        std::size_t total = 0;
        for (long long s : sizes) {
            counts.push_back(static_cast<std::size_t>(s));
            offsets.push_back(asCount(total));
            byteCounts.push_back(asCount(static_cast<std::size_t>(s)));
            total += static_cast<std::size_t>(s);
        }
        asCount(total);
        all.resize(total);
    }
    check(MPI_Gatherv(local.data(), asCount(local.size()), MPI_BYTE, all.data(), byteCounts.data(), offsets.data(),
                      MPI_BYTE, root, worldComm),
          "Gatherv");
}

void MpiCommunicator::broadcast(std::span<std::byte> bytes, int root) const {
    check(MPI_Bcast(bytes.data(), asCount(bytes.size()), MPI_BYTE, root, worldComm), "Bcast");
}

void MpiCommunicator::barrier() const { check(MPI_Barrier(worldComm), "Barrier"); }

const void* MpiCommunicator::native() const { return &worldComm; }

namespace {
const registry::Registrar<Communicator, MpiCommunicator> registerMpi{
    "mpi", "the processes of an MPI launch (mpirun -np N numels run CASE)", MpiCommunicator::parameters()};
}

}  // namespace numels::parallel
