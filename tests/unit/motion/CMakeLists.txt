# The mesh motions without a flow: rigidBody6DoF driven by its weight alone
# (core/motion), and SDA (plugins/motion, linked as objects so that its
# registrar runs).
numels_add_unit_test(NAME test_motion SOURCES RigidBodyMotionTest.cpp ShipDesignAnalysisMotionTest.cpp
  LIBRARIES numels_motion_objects)
