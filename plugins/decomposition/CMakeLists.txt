# Decompositions of a distributed run (family decomposition): simple, metis.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/etc/cmake)
find_package(METIS REQUIRED)
numels_add_plugin(NAME decomposition FAMILY decomposition INSTALL_DIRECTORY ${NUMELS_PLUGIN_INSTALL_DIR}
  SOURCES Simple.cpp Metis.cpp
  LIBRARIES METIS::METIS)
