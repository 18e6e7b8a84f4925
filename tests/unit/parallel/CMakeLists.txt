# Distributed runs (core/parallel, plugins/decomposition, plugins/communicator):
# local meshes of every rank built in one process, and the communicator and
# halo exchange, and the function objects (plugins/functions) under mpirun on
# 1, 2 and 4 ranks (oversubscribed).
numels_add_unit_test(NAME test_parallel
  SOURCES LocalMeshTest.cpp
  LIBRARIES numels_mesh_objects numels_decomposition_objects)

add_executable(test_parallel_mpi MpiCommunicatorTest.cpp DistributedKrylovTest.cpp FieldGatherTest.cpp
                                 FunctionObjectsMpiTest.cpp)
target_link_libraries(test_parallel_mpi PRIVATE numels_core GTest::gtest GTest::gtest_main numels_mesh_objects
                                                numels_decomposition_objects numels_communicator_objects
                                                numels_linear_objects numels_functions_objects numels_boundary_objects)
target_include_directories(test_parallel_mpi PRIVATE ${PROJECT_SOURCE_DIR}/plugins/functions
                                                     ${PROJECT_SOURCE_DIR}/tests/unit/functions)
target_compile_options(test_parallel_mpi PRIVATE ${NUMELS_WARNINGS})
set_target_properties(test_parallel_mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
find_program(NUMELS_MPIEXEC NAMES mpiexec mpirun)
foreach(ranks 1 2 4)
  add_test(NAME parallel.mpi.ranks${ranks}
           COMMAND ${NUMELS_MPIEXEC} --oversubscribe -np ${ranks} $<TARGET_FILE:test_parallel_mpi>)
  # Open MPI refuses root unless told; CI runs as root in a container.
  set_tests_properties(parallel.mpi.ranks${ranks} PROPERTIES LABELS "unit;quick;mpi" TIMEOUT 120
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endforeach()

# Until the time loop runs distributed, a run started on several ranks stops
# before it writes anything, instead of running copies over one output.
add_test(NAME parallel.mpi.runOnRanksSaysItIsNotWired
         COMMAND ${NUMELS_MPIEXEC} --oversubscribe -np 2 $<TARGET_FILE:numels> run ${PROJECT_SOURCE_DIR}/cases/cavity)
set_tests_properties(parallel.mpi.runOnRanksSaysItIsNotWired PROPERTIES LABELS "errors;quick;mpi" TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "started on 2 MPI ranks, but numels does not run a case distributed yet"
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
