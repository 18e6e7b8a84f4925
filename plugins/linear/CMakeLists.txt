# Linear solvers (family linearSolver): cholmod (SuiteSparse), pcg, bicgstab,
# amg (hypre BoomerAMG), and their preconditioners. hypre brings MPI: this
# shared object links it, the core and the program do not.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/etc/cmake)
find_package(CHOLMOD REQUIRED)
find_package(HYPRE 2.20 REQUIRED)
numels_add_plugin(NAME linear FAMILY linearSolver INSTALL_DIRECTORY ${NUMELS_PLUGIN_INSTALL_DIR}
  SOURCES Cholmod.cpp Pcg.cpp BiCgStab.cpp Preconditioner.cpp DiagonalPreconditioner.cpp DiagonalIncompleteLu.cpp
          IncompleteLu.cpp HypreSession.cpp BoomerAmg.cpp Amg.cpp
  LIBRARIES CHOLMOD::CHOLMOD HYPRE::HYPRE)
