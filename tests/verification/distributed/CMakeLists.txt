# A case on 1, 2 and 4 MPI ranks gives the one-process results
# (DistributedRunTest.cpp). Oversubscribed on these 2-core machines: idle
# ranks yield, and MPI tests run one at a time (RESOURCE_LOCK), as busy-waiting
# ranks of two such tests slowed each other past their timeouts. Open MPI
# refuses root unless told, and CI runs as root in a container.
find_program(NUMELS_MPIEXEC NAMES mpiexec mpirun)
add_executable(distributedRunVerification DistributedRunTest.cpp)
target_link_libraries(distributedRunVerification PRIVATE numels_verification_support GTest::gtest GTest::gtest_main)
target_compile_options(distributedRunVerification PRIVATE ${NUMELS_WARNINGS})
set_target_properties(distributedRunVerification PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(distributedRunVerification numels_all_plugins)
foreach(ranks 1 2 4)
  add_test(NAME DistributedRun.ranks${ranks}
           COMMAND ${NUMELS_MPIEXEC} --oversubscribe -np ${ranks} $<TARGET_FILE:distributedRunVerification>)
  set_tests_properties(DistributedRun.ranks${ranks} PROPERTIES LABELS "verification;mpi" TIMEOUT 300
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1"
                       RESOURCE_LOCK mpi)
endforeach()
# Busy ranks on two cores stall each other whenever another test takes a
# core (a 4-rank run took 21 s alone and timed out at 300 s beside the suite,
# and a 2-rank one beside two suites): they run alone.
set_tests_properties(DistributedRun.ranks2 DistributedRun.ranks4 PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)

# The user's command: mpirun -np 2 numels run CASE, and --restart across rank counts.
add_test(NAME DistributedRun.CommandLineOnTwoRanksWritesWhatOneProcessWrites
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpirun-cli-test.sh $<TARGET_FILE:numels> ${NUMELS_MPIEXEC}
                 ${PROJECT_SOURCE_DIR}/cases/cavity)
set_tests_properties(DistributedRun.CommandLineOnTwoRanksWritesWhatOneProcessWrites PROPERTIES
                     LABELS "verification;mpi" TIMEOUT 300 PASS_REGULAR_EXPRESSION "PASS:" FAIL_REGULAR_EXPRESSION "FAIL:"
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_mpi_yield_when_idle=1"
                     RESOURCE_LOCK mpi)
