# Function objects (plugins/functions), the load sums under forces (core/fvm) and the cell locator (core/fields).
numels_add_unit_test(NAME test_functions SOURCES FunctionObjectTest.cpp VofFunctionsTest.cpp ForcesTest.cpp
  LIBRARIES numels_functions_objects numels_mesh_objects numels_boundary_objects numels_regions_objects)
target_include_directories(test_functions PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/fields)
