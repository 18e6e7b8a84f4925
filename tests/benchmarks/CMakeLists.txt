# Benchmarks: timing, not tests (not in ctest). Build and run:
#   ninja -C build alphaTransportBench cavityBench damBreakObstacleBench memoryBench scalingBench pressureSolveBench && build/tests/alphaTransportBench && ...

# numels_add_benchmark(NAME <name> SOURCES <files>): a program in build/tests/ that runs cases in-process.
function(numels_add_benchmark)
  cmake_parse_arguments(B "" "NAME" "SOURCES" ${ARGN})
  add_executable(${B_NAME} ${B_SOURCES})
  target_link_libraries(${B_NAME} PRIVATE numels_verification_support)
  target_compile_options(${B_NAME} PRIVATE ${NUMELS_WARNINGS})
  set_target_properties(${B_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_dependencies(${B_NAME} numels_all_plugins)
endfunction()

numels_add_benchmark(NAME alphaTransportBench SOURCES AlphaTransportBench.cpp)
numels_add_benchmark(NAME cavityBench SOURCES CavityBench.cpp)
numels_add_benchmark(NAME damBreakObstacleBench SOURCES DamBreakObstacleBench.cpp)
numels_add_benchmark(NAME floatingBodyBench SOURCES FloatingBodyBench.cpp)
numels_add_benchmark(NAME memoryBench SOURCES MemoryBench.cpp)
numels_add_benchmark(NAME scalingBench SOURCES ScalingBench.cpp)
numels_add_benchmark(NAME distributedBench SOURCES DistributedBench.cpp)
numels_add_benchmark(NAME waveTankBench SOURCES WaveTankBench.cpp)
numels_add_benchmark(NAME hullMeshBench SOURCES HullMeshBench.cpp)
numels_add_benchmark(NAME hullTowBench SOURCES HullTowBench.cpp)
# The two-phase pressure matrix of the linear-solver unit tests, at benchmark sizes.
numels_add_benchmark(NAME pressureSolveBench
  SOURCES PressureSolveBench.cpp ${PROJECT_SOURCE_DIR}/tests/unit/linear/TwoPhasePressure.cpp)
target_include_directories(pressureSolveBench PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/linear)
