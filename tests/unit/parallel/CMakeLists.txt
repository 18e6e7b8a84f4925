# Distributed runs (core/parallel, plugins/decomposition, plugins/communicator):
# local meshes of every rank built in one process, and the communicator and
# halo exchange, and the function objects (plugins/functions) under mpirun on
# 1, 2 and 4 ranks (oversubscribed).
numels_add_unit_test(NAME test_parallel
  SOURCES LocalMeshTest.cpp
  LIBRARIES numels_mesh_objects numels_decomposition_objects)

add_executable(test_parallel_mpi MpiCommunicatorTest.cpp DistributedKrylovTest.cpp DistributedAmgTest.cpp
                                FieldGatherTest.cpp FunctionObjectsMpiTest.cpp
                                ${PROJECT_SOURCE_DIR}/tests/unit/linear/TwoPhasePressure.cpp)
numels_unity_batches(test_parallel_mpi)
target_link_libraries(test_parallel_mpi PRIVATE numels_core GTest::gtest GTest::gtest_main numels_mesh_objects
                                                numels_decomposition_objects numels_communicator_objects
                                                numels_linear_objects numels_functions_objects numels_boundary_objects)
target_include_directories(test_parallel_mpi PRIVATE ${PROJECT_SOURCE_DIR}/plugins/functions
                                                     ${PROJECT_SOURCE_DIR}/tests/unit/functions)
target_compile_options(test_parallel_mpi PRIVATE ${NUMELS_WARNINGS})
# The AMG tests read BoomerAMG's counters and use the two-phase pressure equation.
target_include_directories(test_parallel_mpi PRIVATE ${PROJECT_SOURCE_DIR}/plugins ${PROJECT_SOURCE_DIR}/tests/unit/linear)
set_target_properties(test_parallel_mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
find_program(NUMELS_MPIEXEC NAMES mpiexec mpirun)
foreach(ranks 1 2 4)
  add_test(NAME parallel.mpi.ranks${ranks}
           COMMAND ${NUMELS_MPIEXEC} --oversubscribe -np ${ranks} $<TARGET_FILE:test_parallel_mpi>)
  # Open MPI refuses root unless told; CI runs as root in a container.
  set_tests_properties(parallel.mpi.ranks${ranks} PROPERTIES LABELS "unit;quick;mpi" TIMEOUT 120
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1"
                       RESOURCE_LOCK mpi)
endforeach()
# Four busy ranks on two cores stall each other whenever another test takes
# a core (a 4-rank run took 21 s alone and timed out at 300 s beside the
# suite): they run alone.
set_tests_properties(parallel.mpi.ranks4 PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
