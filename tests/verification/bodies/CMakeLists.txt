# A free rigid body the mesh is attached to (motion rigidBody6DoF, algorithm/BodyCoupling) in the two-phase mode.
numels_add_verification_test(NAME bodiesVerification SOURCES FloatingBoxTest.cpp)
