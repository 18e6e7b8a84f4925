#include "HypreSession.hpp"

#include "parallel/Communicator.hpp"

#include <HYPRE_utilities.h>

#include <cstdlib>
#include <stdexcept>

namespace numels::linear {

namespace {

class HypreSession {
public:
    HypreSession() {
        int initialised = 0;
        MPI_Initialized(&initialised);
        if (!initialised) {
            if (!parallel::launchedByMpi()) {
                // An OpenMPI singleton that only ever talks to itself: without
                // these it starts an orted daemon and probes the network
                // transports, 0.32-0.40 s at start and 0.05 s at exit on the
                // development machine; with them 0.03 s and 0.003 s. The self
                // transport alone keeps it off /dev/shm and the network (a
                // container's small /dev/shm draws warnings). A value the
                // user set is kept; other MPIs ignore the names.
                setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
                setenv("OMPI_MCA_pml", "ob1", 0);
                setenv("OMPI_MCA_btl", "self", 0);
            }
            // FUNNELED: hypre is called from the thread that runs the solver
            // only, while other threads may exist (OpenMP loops elsewhere).
            int provided = 0;
            if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
                throw std::runtime_error("MPI could not be initialised for hypre (MPI_Init_thread failed)");
            startedMpi_ = true;
        }
        HYPRE_Init();
    }
    ~HypreSession() {
        HYPRE_Finalize();
        int finalised = 0;
        MPI_Finalized(&finalised);
        if (startedMpi_ && !finalised) MPI_Finalize();
    }
    HypreSession(const HypreSession&) = delete;
    HypreSession& operator=(const HypreSession&) = delete;

private:
    bool startedMpi_ = false;
};

void startHypre() {
    // Constructed on first use; destroyed at exit, after every solver that
    // was made by the program (they are gone before static destruction).
    static const HypreSession session;
}

}  // namespace

MPI_Comm hypreCommunicator(const parallel::Communicator& comm) {
    if (const void* native = comm.native()) {
        startHypre();  // MPI is up: the communicator initialised it
        return *static_cast<const MPI_Comm*>(native);
    }
    // Under a launcher the mpi communicator initialises MPI (it makes Open
    // MPI's symbols global first, which its transports need), not hypre.
    if (parallel::launchedByMpi()) parallel::world();
    startHypre();
    return MPI_COMM_SELF;
}

}  // namespace numels::linear
