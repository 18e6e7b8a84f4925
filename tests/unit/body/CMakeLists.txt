# Rigid-body dynamics (core/body): no mesh, no fields.
numels_add_unit_test(NAME test_body SOURCES RigidBodyTest.cpp BodyInputTest.cpp)
