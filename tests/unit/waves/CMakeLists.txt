# Waves and zones (core/waves, plugins/waves, plugins/zones) and the wave inlet
# conditions (plugins/boundary), linked as objects so that their registrars run.
numels_add_unit_test(NAME test_waves SOURCES WaveTheoryTest.cpp WaveAnalysisTest.cpp WetFaceAreaTest.cpp ZoneTest.cpp
  LIBRARIES numels_waves_objects numels_zones_objects numels_boundary_objects numels_mesh_objects)
target_include_directories(test_waves PRIVATE ${PROJECT_SOURCE_DIR}/plugins/boundary ${PROJECT_SOURCE_DIR}/tests/unit/fields)
