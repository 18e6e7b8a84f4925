# Threads change nothing (ThreadsTest.cpp, threads-cli-test.sh). ctest runs tests side
# by side on few cores, so these 2-thread runs wait passively (OMP_WAIT_POLICY): a
# spinning OpenMP thread on an oversubscribed machine slows a run tenfold, and these
# tests are about the results, not the speed.
add_executable(threadsVerification ThreadsTest.cpp)
target_link_libraries(threadsVerification PRIVATE numels_verification_support GTest::gmock GTest::gtest GTest::gtest_main)
target_compile_options(threadsVerification PRIVATE ${NUMELS_WARNINGS})
set_target_properties(threadsVerification PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(threadsVerification numels_all_plugins)
gtest_discover_tests(threadsVerification DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive")
numels_label_discovered_tests(threadsVerification verification)

# The command line: `numels run --threads 2` logs its thread count and writes what --threads 1 writes.
add_test(NAME Threads.CommandLineRunOnTwoThreadsWritesTheFilesOfOne
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/threads-cli-test.sh $<TARGET_FILE:numels> ${PROJECT_SOURCE_DIR}/cases/cavity)
set_tests_properties(Threads.CommandLineRunOnTwoThreadsWritesTheFilesOfOne PROPERTIES
                     LABELS "verification;quick" PASS_REGULAR_EXPRESSION "PASS:" FAIL_REGULAR_EXPRESSION "FAIL:"
                     ENVIRONMENT "OMP_WAIT_POLICY=passive")
