# Rigid-body dynamics (core/body: no mesh, no fields) and the force models
# (plugins/forces, linked as objects so that their registrars run).
numels_add_unit_test(NAME test_body SOURCES RigidBodyTest.cpp BodyInputTest.cpp ForceModelTest.cpp AitkenRelaxationTest.cpp PrescribedMotionTest.cpp
  TorsionalForceTest.cpp TimeSeriesLoadTest.cpp
  LIBRARIES numels_forces_objects)
