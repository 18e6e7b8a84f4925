# The communicator of distributed runs (family communicator): mpi.
# The only plugin that links MPI: the core and the program stay serial.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/etc/cmake)
# Only the C API is used (mpi.h), not the deprecated C++ bindings.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)
numels_add_plugin(NAME communicator FAMILY communicator INSTALL_DIRECTORY ${NUMELS_PLUGIN_INSTALL_DIR}
  SOURCES MpiCommunicator.cpp
  LIBRARIES MPI::MPI_CXX ${CMAKE_DL_LIBS})
