# Tests: unit/ (GoogleTest, one executable per module), errors/ (bad input
# gives one clear message and a non-zero exit), verification/ (cases against
# published data), plugin-sdk/ (an out-of-tree plugin against the installed core).
find_package(GTest REQUIRED)
include(GoogleTest)
find_program(NUMELS_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)

# Labels for the tests gtest_discover_tests() finds: with CMake 3.25 its
# PROPERTIES cannot carry a list (only the first label survives), so the
# labels are set by a script ctest includes after discovery.
function(numels_label_discovered_tests target)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake
       "set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${ARGN}\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
endfunction()

# Test files compile in batches of eight (one translation unit a batch): each
# file's cost is mostly parsing gtest and the core headers, so CI builds in far
# less time. A batch needs its files' file-local names to differ.
function(numels_unity_batches target)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endfunction()

# numels_add_unit_test(NAME <name> SOURCES <files> [LIBRARIES <libs>])
function(numels_add_unit_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBRARIES;DEPENDS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  numels_unity_batches(${T_NAME})
  target_link_libraries(${T_NAME} PRIVATE numels_core GTest::gmock GTest::gtest GTest::gtest_main ${T_LIBRARIES})
  target_compile_options(${T_NAME} PRIVATE ${NUMELS_WARNINGS})
  target_compile_definitions(${T_NAME} PRIVATE NUMELS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               NUMELS_PLUGIN_DIR="${NUMELS_PLUGIN_OUTPUT_DIR}")
  if(T_DEPENDS)
    add_dependencies(${T_NAME} ${T_DEPENDS})
  endif()
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60)
  numels_label_discovered_tests(${T_NAME} unit quick)
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/* ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT dir MATCHES "plugin-sdk$")
    add_subdirectory(${dir})
  endif()
endforeach()

# The out-of-tree plugin against the installed numels (label sdk).
add_test(NAME sdk.outOfTreePlugin
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin-sdk/run-sdk-test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(sdk.outOfTreePlugin PROPERTIES LABELS "sdk;plugin" TIMEOUT 600)
