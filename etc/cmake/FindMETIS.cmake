# FindMETIS: the METIS graph partitioner (Debian libmetis-dev).
#
# Provides the imported target METIS::METIS (GLOBAL, for unit tests that link
# a plugin's objects) and METIS_FOUND, METIS_INCLUDE_DIR, METIS_LIBRARY.
# Set METIS_ROOT to point elsewhere.
find_path(METIS_INCLUDE_DIR metis.h PATH_SUFFIXES include)
find_library(METIS_LIBRARY NAMES metis)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(METIS REQUIRED_VARS METIS_LIBRARY METIS_INCLUDE_DIR)

if(METIS_FOUND AND NOT TARGET METIS::METIS)
  add_library(METIS::METIS UNKNOWN IMPORTED GLOBAL)
  set_target_properties(METIS::METIS PROPERTIES IMPORTED_LOCATION ${METIS_LIBRARY}
                                                INTERFACE_INCLUDE_DIRECTORIES ${METIS_INCLUDE_DIR})
endif()
mark_as_advanced(METIS_INCLUDE_DIR METIS_LIBRARY)
