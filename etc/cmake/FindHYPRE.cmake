# FindHYPRE: LLNL's hypre (BoomerAMG algebraic multigrid).
#
# Provides the imported target HYPRE::HYPRE (GLOBAL, like CHOLMOD::CHOLMOD, so
# that unit tests in other directories can link a plugin's objects) and
# HYPRE_FOUND, HYPRE_VERSION, HYPRE_INCLUDE_DIR, HYPRE_LIBRARY, HYPRE_HAVE_MPI.
# Looks in the usual places (Debian's libhypre-dev: /usr/include/hypre,
# libHYPRE.so); set HYPRE_ROOT to point elsewhere.
#
# A hypre built with MPI (HYPRE_HAVE_MPI in HYPRE_config.h, as Debian's is)
# includes mpi.h and calls MPI: the target then carries MPI::MPI_CXX. Only what
# links HYPRE::HYPRE links MPI (in numels: the linear-solver plugin, not the
# core or the program).
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre include/hypre include)
find_library(HYPRE_LIBRARY NAMES HYPRE)

if(HYPRE_INCLUDE_DIR AND EXISTS ${HYPRE_INCLUDE_DIR}/HYPRE_config.h)
  file(STRINGS ${HYPRE_INCLUDE_DIR}/HYPRE_config.h line REGEX "^#define HYPRE_RELEASE_VERSION")
  string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" HYPRE_VERSION "${line}")
  file(STRINGS ${HYPRE_INCLUDE_DIR}/HYPRE_config.h mpi_line REGEX "^#define HYPRE_HAVE_MPI[ \t]+1")
  if(mpi_line)
    set(HYPRE_HAVE_MPI TRUE)
  else()
    set(HYPRE_HAVE_MPI FALSE)
  endif()
endif()

set(mpi_ok TRUE)
if(HYPRE_HAVE_MPI)
  # The CXX component (numels is a C++ project; FindMPI's C component needs
  # the C language enabled), found through mpicxx; MPI_CXX_SKIP_MPICXX keeps
  # the deprecated MPI C++ bindings out of mpi.h.
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI QUIET COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    set(mpi_ok FALSE)
    set(HYPRE_MPI_HINT "hypre is built with MPI but no MPI C library was found (Debian: libopenmpi-dev)")
  endif()
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(HYPRE REQUIRED_VARS HYPRE_LIBRARY HYPRE_INCLUDE_DIR mpi_ok
                                  VERSION_VAR HYPRE_VERSION REASON_FAILURE_MESSAGE "${HYPRE_MPI_HINT}")

if(HYPRE_FOUND AND NOT TARGET HYPRE::HYPRE)
  add_library(HYPRE::HYPRE UNKNOWN IMPORTED GLOBAL)
  set_target_properties(HYPRE::HYPRE PROPERTIES IMPORTED_LOCATION ${HYPRE_LIBRARY}
                                                INTERFACE_INCLUDE_DIRECTORIES ${HYPRE_INCLUDE_DIR})
  if(HYPRE_HAVE_MPI)
    # Seen from every directory, as HYPRE::HYPRE is.
    set_target_properties(MPI::MPI_CXX PROPERTIES IMPORTED_GLOBAL TRUE)
    set_property(TARGET HYPRE::HYPRE APPEND PROPERTY INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
  endif()
endif()
mark_as_advanced(HYPRE_INCLUDE_DIR HYPRE_LIBRARY)
