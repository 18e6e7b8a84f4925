# Out-of-tree numels plugins: built against an installed numels with
# find_package(numels) and numels_add_plugin(), loaded by name from a case.
#   cmake -S tests/plugin-sdk -B build-sdk -DCMAKE_PREFIX_PATH=<numels install prefix>
cmake_minimum_required(VERSION 3.25)
project(numelsPluginExample LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(numels REQUIRED)
numels_add_plugin(NAME minmod FAMILY convection SOURCES Minmod.cpp OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
numels_add_plugin(NAME rudder FAMILY force SOURCES Rudder.cpp OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The rudder's numbers against hand values (run by run-sdk-test.sh): the
# plugin's objects linked in, so that its registrar runs.
add_executable(rudder-check RudderCheck.cpp)
target_link_libraries(rudder-check PRIVATE numels_rudder_objects)
