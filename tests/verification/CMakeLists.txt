# Verification: real cases run through the library and compared with their
# reference (exact solutions, or published data copied into data/ with each
# file's source header). Quick versions carry the label "verification"; the
# full grid sequences also carry "long" (ctest -L long).

# numels_add_verification_test(NAME <name> SOURCES <files> [LABELS <labels>])
function(numels_add_verification_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  numels_unity_batches(${T_NAME})
  target_link_libraries(${T_NAME} PRIVATE numels_verification_support GTest::gmock GTest::gtest GTest::gtest_main)
  target_compile_options(${T_NAME} PRIVATE ${NUMELS_WARNINGS})
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_dependencies(${T_NAME} numels_all_plugins)
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60)
  numels_label_discovered_tests(${T_NAME} verification ${T_LABELS})
endfunction()

add_library(numels_verification_support STATIC CaseRunner.cpp TestFolder.cpp)
target_link_libraries(numels_verification_support PUBLIC numels_core GTest::gtest)
target_compile_definitions(numels_verification_support PUBLIC NUMELS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           NUMELS_REFERENCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                           NUMELS_PLUGIN_DIR="${NUMELS_PLUGIN_OUTPUT_DIR}"
                           NUMELS_TEST_TMP_DIR="${PROJECT_BINARY_DIR}/tests/tmp")
target_include_directories(numels_verification_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(alphaTransport)
add_subdirectory(cavity)
add_subdirectory(skewedCavity)
add_subdirectory(taylorGreen)
add_subdirectory(failedRun)
add_subdirectory(runOutput)
add_subdirectory(restart)
add_subdirectory(signals)
add_subdirectory(plots)
add_subdirectory(channel)
add_subdirectory(stokesLayer)
add_subdirectory(allocation)
add_subdirectory(twoPhase)
add_subdirectory(waves)
add_subdirectory(walls)
add_subdirectory(hulls)
add_subdirectory(threads)
add_subdirectory(distributed)
add_subdirectory(movingMesh)
add_subdirectory(bodies)
