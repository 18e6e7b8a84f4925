numels_add_verification_test(NAME twoPhaseVerification
                             SOURCES StillWaterTest.cpp DamBreakTest.cpp SloshingTest.cpp RayleighTaylorTest.cpp)
numels_add_verification_test(NAME twoPhaseLongVerification SOURCES SloshingLongTest.cpp RayleighTaylorLongTest.cpp
                             LABELS long)
