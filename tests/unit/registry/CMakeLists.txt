numels_add_unit_test(NAME registryTests SOURCES RegistryTest.cpp PluginLoaderTest.cpp
                     DEPENDS numels_boundary numels_mesh numels_testDuplicate numels_testNothing numels_testAbiMismatch)

# Test plugins that the loader must reject, built beside the test (not in the
# built-in plugin folder, which numels scans).
set(test_plugin_dir ${CMAKE_CURRENT_BINARY_DIR}/plugins)
numels_add_plugin(NAME testDuplicate FAMILY meshSource SOURCES plugins/Duplicate.cpp OUTPUT_DIRECTORY ${test_plugin_dir})
numels_add_plugin(NAME testNothing FAMILY meshSource SOURCES plugins/Nothing.cpp OUTPUT_DIRECTORY ${test_plugin_dir})
add_library(numels_testAbiMismatch SHARED plugins/AbiMismatch.cpp)
target_link_libraries(numels_testAbiMismatch PRIVATE numels_core)
set_target_properties(numels_testAbiMismatch PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${test_plugin_dir})
target_compile_definitions(registryTests PRIVATE NUMELS_TEST_PLUGIN_DIR="${test_plugin_dir}")
# The InputError message helper the dictionary tests use too.
target_include_directories(registryTests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/dictionary)
