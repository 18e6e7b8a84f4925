# Mesh geometry and quality (core/mesh) and the meshSource plugins (plugins/mesh),
# the latter linked as objects so that their registrars run.
numels_add_unit_test(NAME test_mesh
  SOURCES MeshGeometryTest.cpp MeshQualityTest.cpp BlockMeshTest.cpp CyclicJoinTest.cpp OpenFoamMeshTest.cpp FoamFileTest.cpp CorruptPolyMeshTest.cpp
  PolyMeshFuzzTest.cpp RigidGridFluxTest.cpp HullMeshTest.cpp
  LIBRARIES numels_mesh_objects)
target_include_directories(test_mesh PRIVATE ${PROJECT_SOURCE_DIR}/plugins/mesh)
