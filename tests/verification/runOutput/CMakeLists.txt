numels_add_verification_test(NAME runOutputVerification SOURCES RunOutputTest.cpp RunLogTest.cpp)
add_test(NAME RunOutput.LogListsEachDefaultOnce
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/log-defaults-test.sh $<TARGET_FILE:numels> ${PROJECT_SOURCE_DIR}/tests/errors/base)
set_tests_properties(RunOutput.LogListsEachDefaultOnce PROPERTIES LABELS "verification;quick"
                     PASS_REGULAR_EXPRESSION "PASS:" FAIL_REGULAR_EXPRESSION "FAIL:")
