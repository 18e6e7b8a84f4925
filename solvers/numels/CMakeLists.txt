file(GLOB NUMELS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(numels ${NUMELS_CLI_SOURCES})
target_link_libraries(numels PRIVATE numels_core)
target_compile_options(numels PRIVATE ${NUMELS_WARNINGS})
set_target_properties(numels PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS numels RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_dependencies(numels numels_all_plugins)
# numels --version: the project version and the git revision at configure time.
target_compile_definitions(numels PRIVATE NUMELS_VERSION="${PROJECT_VERSION}" NUMELS_GIT_REVISION="${NUMELS_GIT_REVISION}")
