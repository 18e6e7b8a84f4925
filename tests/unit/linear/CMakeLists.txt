# Linear solvers: core/linear (CsrMatrix, the family base) and plugins/linear
# (cholmod, pcg, bicgstab, amg), on equations assembled on block meshes.
numels_add_unit_test(NAME unit_linear
  SOURCES LinearTestSupport.cpp CsrMatrixTest.cpp CholmodTest.cpp PcgTest.cpp BiCgStabTest.cpp
          LinearSolverRegistryTest.cpp AllocationTest.cpp TwoPhasePressure.cpp AmgTest.cpp AndersonMixingTest.cpp
  LIBRARIES numels_mesh_objects numels_linear_objects)
# The tests read Cholmod's analysis and BoomerAMG's set-up counters.
target_include_directories(unit_linear PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
