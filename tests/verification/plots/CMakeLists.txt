# The plot scripts of etc/plot on a real run: the dam break with an obstacle
# (OpenFOAM's damBreak tutorial mesh, five blocks, 2 268 cells, not a square
# grid) gives a PNG; an absent field, a missing folder or a bad index is one
# line on stderr and exit 2, never a traceback.
add_test(NAME Plots.ScriptsWorkOnTheDamBreakMeshAndExplainBadInput
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot-test.sh $<TARGET_FILE:numels> ${PROJECT_SOURCE_DIR}
                 ${NUMELS_SYSTEM_PYTHON})
set_tests_properties(Plots.ScriptsWorkOnTheDamBreakMeshAndExplainBadInput PROPERTIES
                     LABELS "verification;quick" PASS_REGULAR_EXPRESSION "PASS: plots" FAIL_REGULAR_EXPRESSION "FAIL:"
                     TIMEOUT 300)
