# Initial values, regions, boundary conditions and prescribed fluxes (core/fields,
# core/fvm, plugins/regions, plugins/boundary, plugins/velocity, plugins/mesh as objects).
numels_add_unit_test(NAME test_fields SOURCES InitialValuesTest.cpp PlaneClippingTest.cpp RegionFractionTest.cpp BoundaryTest.cpp
  PrescribedFluxTest.cpp
  LIBRARIES numels_mesh_objects numels_regions_objects numels_boundary_objects numels_velocity_objects)
