# libnumels_core: what every plugin links to.
file(GLOB_RECURSE NUMELS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(numels_core SHARED ${NUMELS_CORE_SOURCES})
add_library(numels::core ALIAS numels_core)
target_include_directories(numels_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/numels>)
# OpenMP is public: the threaded loops (parallel/Threads.hpp) are inline in headers plugins include.
target_link_libraries(numels_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
                                  PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(numels_core PRIVATE ${NUMELS_WARNINGS})
target_compile_definitions(numels_core PRIVATE NUMELS_PLUGIN_SUBDIR="${CMAKE_INSTALL_LIBDIR}/numels/plugins")
if(NUMELS_INDEX64)
  target_compile_definitions(numels_core PUBLIC NUMELS_INDEX64)
endif()
set_target_properties(numels_core PROPERTIES OUTPUT_NAME numels_core EXPORT_NAME core INSTALL_RPATH "$ORIGIN")
