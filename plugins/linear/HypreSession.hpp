#pragma once
// The start-up hypre needs, and the communicator of its objects. Debian's
// hypre is built with MPI, so hypre's first call needs MPI initialised,
// once per process, by one owner:
//  * a distributed matrix (its communicator's native() is an MPI_Comm): the
//    mpi communicator plugin has initialised MPI when it was made; hypre
//    works on that communicator, every rank holding its owned rows;
//  * a whole matrix in a process an MPI launcher started: the mpi
//    communicator (parallel::world()) initialises MPI, as for a distributed
//    run, and hypre works on MPI_COMM_SELF;
//  * a whole matrix in a process started without a launcher (a serial run):
//    no communicator initialises MPI, so the session starts it as an
//    isolated OpenMPI singleton (no orted daemon, the ob1 layer over the
//    self transport only: 0.03 s instead of 0.4 s of a run) and hypre works
//    on MPI_COMM_SELF. No mpirun is needed, and a run that picks no AMG
//    never starts MPI.
// HYPRE_Init is called once; at exit HYPRE_Finalize, then MPI_Finalize only
// if the session started MPI (else its initialiser finalises it, after
// hypre: the session is made after the communicator, so destroyed before).
// Only this plugin and the mpi communicator link MPI: the core and the
// `numels` program do not.
#include <mpi.h>

namespace numels::parallel {
class Communicator;
}

namespace numels::linear {

/// Starts MPI (as above) and hypre, once per process; the communicator for
/// hypre's matrices, vectors and solvers of a matrix on `comm`. Throws
/// std::runtime_error if MPI cannot be started.
MPI_Comm hypreCommunicator(const parallel::Communicator& comm);

}  // namespace numels::linear
