# The mesh motions (core/motion) without a flow: rigidBody6DoF driven by its weight alone.
numels_add_unit_test(NAME test_motion SOURCES RigidBodyMotionTest.cpp)
