numels_add_verification_test(NAME twoPhaseVerification
  SOURCES StillWaterTest.cpp DamBreakTest.cpp DamBreak3DTest.cpp DamBreak3DAmgTest.cpp DamBreakObstacleTest.cpp SloshingTest.cpp
          RayleighTaylorTest.cpp)
numels_add_verification_test(NAME twoPhaseLongVerification
  SOURCES DamBreak3DLongTest.cpp SloshingLongTest.cpp RayleighTaylorLongTest.cpp LABELS long)
