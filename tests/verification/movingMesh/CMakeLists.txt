# The body-attached moving mesh (core/motion, plugins/motion) in the two-phase mode.
numels_add_verification_test(NAME movingMeshVerification SOURCES MovingMeshTest.cpp ForcedSloshingTest.cpp)
