#pragma once
// The start-up hypre needs. Debian's hypre is built with MPI, so even a
// serial run must have MPI initialised before the first hypre call:
// hypreCommunicator() starts MPI once per process (an OpenMPI singleton, no
// mpirun needed) unless the program already has (a distributed run), then
// calls HYPRE_Init; at exit it calls HYPRE_Finalize, and MPI_Finalize only if
// it was the one to start MPI. A singleton start is told to stay isolated
// (no orted daemon) and to use the ob1 layer over the self transport only,
// which takes it from about 0.4 s to 0.03 s of a run's time. Only this
// plugin links MPI: the core and the `numels` program do not, and a run that
// picks no AMG never starts MPI.
//
// The communicator every hypre object is created on is chosen here and only
// here: MPI_COMM_SELF, each process solving its own whole matrix. A
// distributed run that hands hypre its share of the rows changes this one
// function.
#include <mpi.h>

namespace numels::linear {

/// Starts MPI (if nobody has) and hypre, once per process; the communicator
/// for hypre's matrices, vectors and solvers. Throws std::runtime_error if
/// MPI cannot be started.
MPI_Comm hypreCommunicator();

}  // namespace numels::linear
