# Benchmarks: timing, not tests (not in ctest). Build and run:
#   ninja -C build alphaTransportBench cavityBench damBreakObstacleBench memoryBench scalingBench pressureSolveBench && build/tests/alphaTransportBench && ...
add_executable(alphaTransportBench AlphaTransportBench.cpp)
target_link_libraries(alphaTransportBench PRIVATE numels_verification_support)
target_compile_options(alphaTransportBench PRIVATE ${NUMELS_WARNINGS})
set_target_properties(alphaTransportBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(alphaTransportBench numels_all_plugins)

add_executable(cavityBench CavityBench.cpp)
target_link_libraries(cavityBench PRIVATE numels_verification_support)
target_compile_options(cavityBench PRIVATE ${NUMELS_WARNINGS})
set_target_properties(cavityBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(cavityBench numels_all_plugins)

add_executable(damBreakObstacleBench DamBreakObstacleBench.cpp)
target_link_libraries(damBreakObstacleBench PRIVATE numels_verification_support)
target_compile_options(damBreakObstacleBench PRIVATE ${NUMELS_WARNINGS})
set_target_properties(damBreakObstacleBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(damBreakObstacleBench numels_all_plugins)

add_executable(memoryBench MemoryBench.cpp)
target_link_libraries(memoryBench PRIVATE numels_verification_support)
target_compile_options(memoryBench PRIVATE ${NUMELS_WARNINGS})
set_target_properties(memoryBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(memoryBench numels_all_plugins)

add_executable(scalingBench ScalingBench.cpp)
target_link_libraries(scalingBench PRIVATE numels_verification_support)
target_compile_options(scalingBench PRIVATE ${NUMELS_WARNINGS})
set_target_properties(scalingBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(scalingBench numels_all_plugins)

# The two-phase pressure matrix of the linear-solver unit tests, at benchmark sizes.
add_executable(pressureSolveBench PressureSolveBench.cpp ${PROJECT_SOURCE_DIR}/tests/unit/linear/TwoPhasePressure.cpp)
target_link_libraries(pressureSolveBench PRIVATE numels_verification_support)
target_include_directories(pressureSolveBench PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/linear)
target_compile_options(pressureSolveBench PRIVATE ${NUMELS_WARNINGS})
set_target_properties(pressureSolveBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(pressureSolveBench numels_all_plugins)
