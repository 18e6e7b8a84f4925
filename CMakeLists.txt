cmake_minimum_required(VERSION 3.25)
project(numels VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the solver is benchmarked as built here.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(NUMELS_INDEX64 "Use 64-bit mesh indices" OFF)
option(NUMELS_BUILD_TESTS "Build the unit and verification tests" ON)

include(GNUInstallDirs)
# Build tree mirrors the install tree: bin/, lib/, lib/numels/plugins/ (the program finds
# its plugins relative to itself in both).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(NUMELS_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/numels/plugins)
set(NUMELS_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/numels/plugins)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
# Threads of the cell and face loops (numels run --threads N): GCC's libgomp.
find_package(OpenMP 4.5 REQUIRED COMPONENTS CXX)

set(NUMELS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

set(NUMELS_PLUGIN_MANIFEST_TEMPLATE ${PROJECT_SOURCE_DIR}/etc/cmake/PluginManifest.cpp.in)
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE NUMELS_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
include(etc/cmake/NumelsPlugin.cmake)

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(solvers)

if(NUMELS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(etc/cmake/NumelsInstall.cmake)
