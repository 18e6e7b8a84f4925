# Interrupted runs keep their data: a real child process sent SIGINT and SIGTERM.
foreach(sig INT TERM)
  if(sig STREQUAL "INT")
    set(status 130)
  else()
    set(status 143)
  endif()
  add_test(NAME Signals.SIG${sig}KeepsWholeHistoriesAndACheckpoint
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/signal-test.sh $<TARGET_FILE:numels> ${PROJECT_SOURCE_DIR}/cases/cavity
                   ${sig} ${status})
  set_tests_properties(Signals.SIG${sig}KeepsWholeHistoriesAndACheckpoint PROPERTIES
                       LABELS "verification;quick" PASS_REGULAR_EXPRESSION "PASS: SIG${sig}" FAIL_REGULAR_EXPRESSION "FAIL:")
endforeach()

add_test(NAME Signals.ASecondSIGINTStopsAtOnce
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/second-signal-test.sh $<TARGET_FILE:numels> ${PROJECT_SOURCE_DIR}/cases/cavity)
set_tests_properties(Signals.ASecondSIGINTStopsAtOnce PROPERTIES
                     LABELS "verification;quick" PASS_REGULAR_EXPRESSION "PASS:" FAIL_REGULAR_EXPRESSION "FAIL:")
