numels_add_verification_test(NAME alphaTransportVerification SOURCES ShearFlowTest.cpp ObliqueStepTest.cpp ObliqueStepExact.cpp
  TranslatingColumnTest.cpp)
numels_add_verification_test(NAME alphaTransportLongVerification SOURCES LongTest.cpp ObliqueStepExact.cpp LABELS long)
# Prints every scheme's errors on every grid (the tables of the case READMEs); not a test.
add_executable(alphaTransportReport AlphaTransportReport.cpp ObliqueStepExact.cpp)
target_link_libraries(alphaTransportReport PRIVATE numels_verification_support)
set_target_properties(alphaTransportReport PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_dependencies(alphaTransportReport numels_all_plugins)
