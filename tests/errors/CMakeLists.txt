# Bad input: each gives one clear message on stderr and exit status 2 (the
# status of an InputError in solvers/numels/main.cpp). expect-error.sh fails
# the test on any other status (0, a failed run's 3, a crash) or when stderr
# does not match; the harness tests at the end prove that it does.
set(numels $<TARGET_FILE:numels>)
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect-error.sh)
set(expectSuccess ${CMAKE_CURRENT_SOURCE_DIR}/expect-success.sh)
set(base ${CMAKE_CURRENT_SOURCE_DIR}/base)
set(inputErrorStatus 2)

# numels_error_test(NAME REGEX ARGS...): numels ARGS exits with an input error whose stderr matches REGEX.
function(numels_error_test name regex)
  add_test(NAME errors.${name} COMMAND ${expect} ${inputErrorStatus} "${regex}" ${numels} ${ARGN})
  set_tests_properties(errors.${name} PROPERTIES LABELS "errors;quick")
endfunction()

# Exit status 0, nothing on stderr and "Case OK" on stdout (PASS_REGULAR_EXPRESSION
# alone would ignore the exit status).
add_test(NAME errors.baseCaseIsValid COMMAND ${expectSuccess} "^Case OK" ${numels} check ${base})
set_tests_properties(errors.baseCaseIsValid PROPERTIES LABELS "errors;quick")

add_test(NAME errors.commentsInCaseJson COMMAND ${numels} check ${CMAKE_CURRENT_SOURCE_DIR}/commentedCase)
set_tests_properties(errors.commentsInCaseJson PROPERTIES LABELS "errors;quick" PASS_REGULAR_EXPRESSION "Case OK")

numels_error_test(misspeltScheme "unknown scheme \"cicsam\" for alpha; did you mean \"CICSAM\"\\? \\(names are case-sensitive\\)"
                  check ${base} --set schemes.convection.alpha=cicsam)
numels_error_test(misspeltSchemeListsValidNames "valid vof names: CICSAM, HRIC"
                  check ${base} --set schemes.convection.alpha=CISCAM)
numels_error_test(misspeltKey "--set time.endTme=1: time: unknown key \"endTme\" for time; did you mean \"endTime\""
                  check ${base} --set time.endTme=1)
numels_error_test(misspeltPluginParameter "unknown key \"kGama\" for CICSAM; did you mean \"kGamma\""
                  check ${base} "--set=schemes.convection.alpha={\"type\":\"CICSAM\",\"kGama\":1}")
numels_error_test(wrongType "--set time.endTime=\"soon\": time.endTime: expected number \\[s\\], found \"soon\""
                  check ${base} "--set=time.endTime=\"soon\"")
numels_error_test(missingRequiredKey "time: missing required key \"writeInterval\""
                  check ${base} "--set=time={\"endTime\":1,\"deltaT\":0.1}")
numels_error_test(malformedJson "malformedJson/case.json:4:[0-9]+: JSON syntax error"
                  check ${CMAKE_CURRENT_SOURCE_DIR}/malformedJson)
numels_error_test(missingCaseFolder "no such case folder" check ${CMAKE_CURRENT_SOURCE_DIR}/noSuchCase)
numels_error_test(missingOpenFoamMesh
                  "--set mesh=.*: mesh.path: no OpenFOAM mesh folder \".*/base/constant/polyMesh\" \\(expected points, faces, owner, neighbour and boundary in it\\)"
                  check ${base} "--set=mesh={\"type\":\"openfoam\",\"path\":\"constant/polyMesh\"}")
numels_error_test(negativeVolumeMesh "cell 0 has negative volume" check ${CMAKE_CURRENT_SOURCE_DIR}/invertedBlock)
numels_error_test(unknownPatch "no patch \"outlett\" in the mesh; did you mean \"outlet\""
                  check ${base} "--set=boundary.outlett={\"alpha\":\"zeroGradient\"}")
numels_error_test(missingCondition "missing condition for field \"alpha\" on patch \"walls\""
                  check ${base} "--set=boundary={\"inlet\":{\"alpha\":\"zeroGradient\"},\"outlet\":{\"alpha\":\"zeroGradient\"}}")
numels_error_test(allMissingConditionsAtOnce
                  "2 missing boundary conditions .*\n  missing condition for field \"alpha\" on patch \"outlet\"\n  missing condition for field \"alpha\" on patch \"walls\""
                  check ${base} "--set=boundary={\"inlet\":{\"alpha\":\"zeroGradient\"}}")
numels_error_test(unknownBoundaryCondition "unknown scalar boundary \"fixedvalue\""
                  check ${base} "--set=boundary.walls.alpha=fixedvalue")
numels_error_test(unknownMeshSource "unknown meshSource \"blok\"; did you mean \"block\""
                  check ${base} --set mesh.type=blok)
numels_error_test(missingPlugin "plugin .*libnumels_rudder.so: no such file"
                  check ${base} "--set=plugins=[\"libnumels_rudder.so\"]")
numels_error_test(badOverridePath "--set tiem.endTime=1: no key \"tiem\" in case.json; did you mean \"time\""
                  check ${base} --set tiem.endTime=1)
numels_error_test(setDoubleDot "--set time\\.\\.endTime=1: malformed KEY \"time\\.\\.endTime\": two dots"
                  check ${base} --set time..endTime=1)
numels_error_test(setIndexThenName "--set mesh\\.blocks\\[0\\]cells=\\[4,4,1\\]: malformed KEY .*after \\[0\\]"
                  check ${base} --set "mesh.blocks[0]cells=[4,4,1]")
numels_error_test(setTrailingDot "--set time\\.=1: malformed KEY \"time\\.\": it ends with a dot" check ${base} --set time.=1)
numels_error_test(setEmptyKey "--set =1: malformed KEY \"\": the key is empty" check ${base} --set =1)
numels_error_test(setLeadingPoint "--set time\\.deltaT=\\.5: VALUE \\.5 is not a JSON number; write 0\\.5"
                  check ${base} --set time.deltaT=.5)
numels_error_test(setNegativeLeadingPoint "VALUE -\\.5 is not a JSON number; write -0\\.5"
                  check ${base} --set time.deltaT=-.5)
numels_error_test(unknownModel "unknown model \"incompresible\"" check ${base} --set physics.model=incompresible)
numels_error_test(unknownFamily "unknown family \"convecton\"; did you mean \"convection\"" list convecton)
numels_error_test(unknownCommand "unknown command \"rnu\"" rnu ${base})
numels_error_test(unknownOption "unknown option --restart for check" check ${base} --restart)
numels_error_test(restartWithoutCheckpoint "checkpoint/state.bin: no checkpoint to restart from" run ${base} --restart)
numels_error_test(misspeltModel "unknown model \"incompressibel\"; did you mean \"incompressible\""
                  check ${PROJECT_SOURCE_DIR}/cases/cavity --set physics.model=incompressibel)
numels_error_test(misspeltPressureSolver "unknown linearSolver \"chlomod\"; did you mean \"cholmod\""
                  check ${PROJECT_SOURCE_DIR}/cases/cavity --set solvers.p.type=chlomod)
numels_error_test(misspeltPreconditioner "did you mean \"DIC\""
                  check ${PROJECT_SOURCE_DIR}/cases/cavity "--set=solvers.p={\"type\":\"pcg\",\"preconditioner\":\"dic\"}")
numels_error_test(amgSettingOutOfRange "solvers.p.strongThreshold: expected 0 < strongThreshold < 1, found 1.5"
                  check ${PROJECT_SOURCE_DIR}/cases/cavity "--set=solvers.p={\"type\":\"amg\",\"strongThreshold\":1.5}")
numels_error_test(misspeltAmgPreconditionerKey "solvers.p.amg: unknown key \"smoothr\" .*did you mean \"smoother\""
                  check ${PROJECT_SOURCE_DIR}/cases/cavity
                  "--set=solvers.p={\"type\":\"pcg\",\"preconditioner\":\"AMG\",\"amg\":{\"smoothr\":\"l1Jacobi\"}}")
add_test(NAME errors.listAmgParameters COMMAND ${expectSuccess} "strongThreshold +number +\\(optional\\)" ${numels} list linearSolver amg)
set_tests_properties(errors.listAmgParameters PROPERTIES LABELS "errors;quick")
numels_error_test(misspeltCorrection "unknown choice \"overrelaxed\"; did you mean \"overRelaxed\""
                  check ${PROJECT_SOURCE_DIR}/cases/cavity --set schemes.nonOrthogonalCorrection=overrelaxed)
numels_error_test(functionNameTakenByTheRun "the name \"alpha\" is taken by the run's own output"
                  check ${base} "--set=output.functions=[{\"type\":\"probes\",\"name\":\"alpha\",\"fields\":[\"alpha\"],\"points\":[[0.5,0.5,0.05]]}]")
numels_error_test(functionNameEscapesOutput "the name \"../../escaped\" names files under output/, so it must be a plain file name"
                  check ${base} "--set=output.functions=[{\"type\":\"probes\",\"name\":\"../../escaped\",\"fields\":[\"alpha\"],\"points\":[[0.5,0.5,0.05]]}]")
numels_error_test(gaugesWithoutGravityNeedADirection
                  "output.functions\\[0\\].direction: this run has no gravity, so the gauges need \"direction\""
                  check ${base} "--set=output.functions=[{\"type\":\"interfaceHeight\",\"name\":\"gauges\",\"points\":[[0.5,0.5,0.05]]}]")
numels_error_test(sinusoidalSurfaceNeedsUp "missing required key \"up\" .* for sinusoidalSurface"
                  check ${base} "--set=initial.alpha={\"value\":0,\"regions\":[{\"type\":\"sinusoidalSurface\",\"level\":0.5,\"amplitude\":0.1,\"wavelength\":2,\"value\":1}]}")
numels_error_test(forcesUnknownPatch "output.functions\\[0\\].patches: no patch \"lidd\" in the mesh; did you mean \"lid\"\\?"
                  check ${PROJECT_SOURCE_DIR}/cases/cavity "--set=output.functions=[{\"type\":\"forces\",\"name\":\"lid\",\"patches\":[\"lidd\"],\"centreOfRotation\":[0.5,0.5,0.05]}]")
numels_error_test(forcesWithoutViscosity "viscosityField: this run has no dynamic viscosity field \"Mu\"; did you mean \"mu\"\\? \\(names are case-sensitive\\)"
                  check ${PROJECT_SOURCE_DIR}/cases/cavity "--set=output.functions=[{\"type\":\"forces\",\"name\":\"lid\",\"patches\":[\"lid\"],\"centreOfRotation\":[0.5,0.5,0.05],\"viscosityField\":\"Mu\"}]")
numels_error_test(forcesWithoutFlow "pressureField: this run has no pressure field \"p\""
                  check ${base} "--set=output.functions=[{\"type\":\"forces\",\"name\":\"walls\",\"patches\":[\"walls\"],\"centreOfRotation\":[0,0,0]}]")
numels_error_test(bodiesInTwoPhaseOnly "bodies: this section is solved by physics.model \"twoPhase\" only so far \\(the case's is \"alphaTransport\"\\)"
                  check ${base} "--set=bodies=[{\"name\":\"hull\",\"patches\":[\"walls\"],\"centreOfMass\":[0,0,0]}]")
numels_error_test(wallRoughnessBelowZero "walls.plate.ks: expected a roughness height of 0 or more"
                  check ${PROJECT_SOURCE_DIR}/cases/flatPlate "--set=walls.plate={\"type\":\"roughWall\",\"ks\":-1e-4}")
numels_error_test(wallModelOnNonWallPatch "walls.top: a wall model on patch \"top\", which is not a wall \\(type patch\\)"
                  check ${PROJECT_SOURCE_DIR}/cases/flatPlate "--set=walls.top=smoothWall")
numels_error_test(wallModelOnMissingPatch "walls.plat: the mesh has no patch \"plat\"; did you mean \"plate\"\\?"
                  check ${PROJECT_SOURCE_DIR}/cases/flatPlate "--set=walls.plat=smoothWall")
numels_error_test(roughWallBelowTheRoughness "walls.plate: a first cell centre at y = [0-9.]+ m .* lies below [0-9.]+ m, where the rough log law"
                  check ${PROJECT_SOURCE_DIR}/cases/flatPlate "--set=walls.plate={\"type\":\"roughWall\",\"ks\":0.1}")
numels_error_test(wallsWithoutAFlow "walls: this section is solved by physics.model \"incompressible\" or \"twoPhase\""
                  check ${base} "--set=walls={\"walls\":\"smoothWall\"}")
numels_error_test(turbulenceMisspelt "turbulence: unknown turbulence \"BaldwinLomx\".*did you mean \"BaldwinLomax\"\\?"
                  check ${PROJECT_SOURCE_DIR}/cases/flatPlate "--set=turbulence=BaldwinLomx")
numels_error_test(turbulenceWithoutAFlow "turbulence: this section is solved by physics.model \"incompressible\" or \"twoPhase\""
                  check ${base} "--set=turbulence=BaldwinLomax")
numels_error_test(bodyMissingKey "bodies\\[0\\]: missing required key \"patches\""
                  check ${base} "--set=bodies=[{\"name\":\"hull\"}]")

# The harness itself: each of these must fail (WILL_FAIL), so that a numels that
# accepts bad input, exits with the wrong status or prints the wrong message
# cannot pass an error test.
add_test(NAME errors.harness.exitZeroFails COMMAND ${expect} ${inputErrorStatus} "." ${numels} check ${base})
add_test(NAME errors.harness.wrongStatusFails COMMAND ${expect} 3 "unknown command \"rnu\"" ${numels} rnu ${base})
add_test(NAME errors.harness.wrongMessageFails COMMAND ${expect} ${inputErrorStatus} "unknown option" ${numels} rnu ${base})
add_test(NAME errors.harness.errorIsNoSuccess COMMAND ${expectSuccess} "." ${numels} rnu ${base})
add_test(NAME errors.harness.wrongOutputIsNoSuccess COMMAND ${expectSuccess} "^Case not OK" ${numels} check ${base})
# A message of several lines must match every line: the first alone is not enough.
add_test(NAME errors.harness.oneOfSeveralLinesFails COMMAND ${expect} ${inputErrorStatus}
         "unknown command \"rnu\"\n  no such second line" ${numels} rnu ${base})
set_tests_properties(errors.harness.exitZeroFails errors.harness.wrongStatusFails errors.harness.wrongMessageFails
                     errors.harness.errorIsNoSuccess errors.harness.wrongOutputIsNoSuccess errors.harness.oneOfSeveralLinesFails
                     PROPERTIES WILL_FAIL TRUE LABELS "errors;quick")

# The command line's own answers: --version and COMMAND --help exit 0 before any case is read.
add_test(NAME errors.version COMMAND ${numels} --version)
set_tests_properties(errors.version PROPERTIES LABELS "errors;quick"
                     PASS_REGULAR_EXPRESSION "^numels ${PROJECT_VERSION} \\(git [0-9a-f]+\\), plugin ABI [0-9]+")
foreach(command run check list)
  add_test(NAME errors.${command}Help COMMAND ${numels} ${command} --help)
  set_tests_properties(errors.${command}Help PROPERTIES LABELS "errors;quick"
                       PASS_REGULAR_EXPRESSION "usage: numels ${command}.*exit status:.*0 .*2 ")
endforeach()
add_test(NAME errors.runHelpListsRestart COMMAND ${numels} help run)
set_tests_properties(errors.runHelpListsRestart PROPERTIES LABELS "errors;quick"
                     PASS_REGULAR_EXPRESSION "--restart +continue from CASE/checkpoint")
numels_error_test(helpForUnknownCommand "unknown command \"rnu\"" help rnu)

# Input that names the wrong thing gets told what it should be.
numels_error_test(openFoamCaseFolderForMesh "is not a polyMesh folder .*did you mean \".*damBreak/constant/polyMesh\"\\?"
                  check ${base} "--set=mesh={\"type\":\"openfoam\",\"path\":\"${PROJECT_SOURCE_DIR}/tests/fixtures/mesh/damBreak\"}")
numels_error_test(pluginPathNotAFolder "NUMELS_PLUGIN_PATH: .*/case.json is a file, not a folder" list)
set_tests_properties(errors.pluginPathNotAFolder PROPERTIES ENVIRONMENT "NUMELS_PLUGIN_PATH=${base}/case.json")
numels_error_test(pluginPathMissing "NUMELS_PLUGIN_PATH: /nonexistent/numels does not exist" list)
set_tests_properties(errors.pluginPathMissing PROPERTIES ENVIRONMENT "NUMELS_PLUGIN_PATH=/nonexistent/numels")

# `numels list` finds a family under the case key that names its plugins too.
add_test(NAME errors.listFamilyByCaseKey COMMAND ${expectSuccess} "surfaceFieldValue" ${numels} list functions)
set_tests_properties(errors.listFamilyByCaseKey PROPERTIES LABELS "errors;quick")

# Keys that need no mesh are checked before the mesh is built: the typo is
# reported, not the (here unbuildable) mesh.
numels_error_test(keysCheckedBeforeTheMesh "time: unknown key \"endTme\""
                  check ${base} --set time.endTme=1 "--set=mesh={\"type\":\"openfoam\",\"path\":\"nowhere\"}")

# Patterns in boundary: a regular expression over patch names gives a condition
# to every patch it matches; an exact name wins; two patterns for one patch
# are an error; a pattern that matches nothing is an error.
add_test(NAME errors.boundaryPatternServesMatchingPatches COMMAND ${expectSuccess} "^Case OK" ${numels} check ${base}
         "--set=boundary={\"(in|out)let\":{\"alpha\":\"zeroGradient\"},\"walls\":{\"alpha\":\"zeroGradient\"}}")
set_tests_properties(errors.boundaryPatternServesMatchingPatches PROPERTIES LABELS "errors;quick")
numels_error_test(boundaryPatternsOverlap "patch \"inlet\" matches both \"[(]in[|]out[)]let\" and \"in[.][*]\" for field \"alpha\""
                  check ${base} "--set=boundary={\"(in|out)let\":{\"alpha\":\"zeroGradient\"},\"in.*\":{\"alpha\":\"zeroGradient\"},\"walls\":{\"alpha\":\"zeroGradient\"}}")
numels_error_test(boundaryPatternMatchesNothing "the pattern \"wal[.][*]s2\" matches no patch"
                  check ${base} "--set=boundary={\"wal.*s2\":{\"alpha\":\"zeroGradient\"},\"inlet\":{\"alpha\":\"zeroGradient\"}}")
add_test(NAME errors.listSectionKeys COMMAND ${expectSuccess} "writeControl +one of +\"adjustableRunTime\"" ${numels} list time)
set_tests_properties(errors.listSectionKeys PROPERTIES LABELS "errors;quick")

# twoPhase: bad phases, initial alpha, gravity and free-surface conditions, each before any step.
set(stillWater ${PROJECT_SOURCE_DIR}/cases/stillWater)
numels_error_test(twoPhaseWithoutPhase2 "physics.phase2: expected object, found null"
                  check ${stillWater} "--set=physics.phase2=null")
numels_error_test(twoPhaseNonPositiveDensity "physics.phase1.rho: expected a positive density"
                  check ${stillWater} --set physics.phase1.rho=0)
numels_error_test(twoPhaseNegativeViscosity "physics.phase2.nu: expected a non-negative viscosity"
                  check ${stillWater} --set physics.phase2.nu=-1)
numels_error_test(twoPhaseAlphaOutsideZeroOne "initial.alpha: the initial volume fraction must lie in \\[0, 1\\]"
                  check ${stillWater} --set initial.alpha.value=1.5)
numels_error_test(twoPhaseGravityNotAVector "physics.gravity: expected 3-vector \\[m/s2\\], found \\[0,-9.81\\]"
                  check ${stillWater} "--set=physics.gravity=[0,-9.81]")
numels_error_test(freeSurfaceConditionOnTheWrongField "boundary.walls.alpha: fixedFluxPressure balances gravity on p_rgh; it cannot serve \"alpha\""
                  check ${stillWater} --set boundary.walls.alpha=fixedFluxPressure)
numels_error_test(prghPressureOnAVector "boundary.walls.U.type: unknown vector boundary \"prghPressure\""
                  check ${stillWater} "--set=boundary.walls.U={\"type\":\"prghPressure\",\"p\":0}")
numels_error_test(prghPressureOnTheWrongField "prghPressure sets p_rgh from a pressure; it cannot serve \"alpha\""
                  check ${stillWater} "--set=boundary.walls.alpha={\"type\":\"prghPressure\",\"p\":0}")

# numels check --ranks N: the decomposition report, and its bad input.
add_test(NAME errors.checkRanksReportsTheDecomposition COMMAND ${expectSuccess}
         "Decomposition for 3 ranks \\(simple\\):" ${numels} check ${base} --ranks 3 --set decomposition="simple")
set_tests_properties(errors.checkRanksReportsTheDecomposition PROPERTIES LABELS "errors;quick")
numels_error_test(checkRanksNotANumber "--ranks: expected a whole number of ranks >= 1 .*found \"two\""
                  check ${base} --ranks two)
numels_error_test(checkRanksMoreThanCells "decomposition: rank [0-9]+ of 100000 owns no cells"
                  check ${base} --ranks 100000 --set decomposition="simple")
numels_error_test(misspeltDecomposition "unknown decomposition \"Metis\"; did you mean \"metis\""
                  check ${base} --set decomposition="Metis")
numels_error_test(simpleSlabsNotTheRanks "decomposition.n: 2 x 2 x 1 slabs for 3 ranks"
                  check ${base} --ranks 3 --set decomposition={"type":"simple","n":[2,2,1]})
# numels run --threads N: a whole number of at least 1, rejected before the case is read.
numels_error_test(threadsZero "--threads: expected a whole number of threads >= 1 \\(e.g. --threads 2\\), found \"0\""
                  run ${base} --threads 0)
numels_error_test(threadsNegative "--threads: expected a whole number of threads >= 1 .*found \"-2\"" run ${base} --threads=-2)
numels_error_test(threadsNotANumber "--threads: expected a whole number of threads >= 1 .*found \"two\"" run ${base} --threads two)
numels_error_test(threadsFraction "--threads: expected a whole number of threads >= 1 .*found \"1.5\"" run ${base} --threads 1.5)
numels_error_test(threadsWithoutNumber "--threads needs a number of threads N >= 1" run ${base} --threads)
numels_error_test(threadsOnlyForRun "unknown option --threads for check" check ${base} --threads 2)
add_test(NAME errors.runHelpSaysThreads COMMAND ${expectSuccess} "--threads N +run the cell and face loops on N threads"
         ${numels} run --help)
set_tests_properties(errors.runHelpSaysThreads PROPERTIES LABELS "errors;quick")

# The moving mesh: a misspelt motion or DoF, a mode that has no moving mesh.
set(heaving "--set=motion={\"type\":\"prescribed\",\"heave\":{\"type\":\"sine\",\"amplitude\":0.01,\"period\":1}}")
numels_error_test(misspeltMotion "unknown motion \"prescibed\"; did you mean \"prescribed\""
                  check ${stillWater} "--set=motion={\"type\":\"prescibed\"}")
numels_error_test(misspeltMotionDof "unknown key \"heav\" for prescribed; did you mean \"heave\""
                  check ${stillWater} "--set=motion={\"type\":\"prescribed\",\"heav\":{\"type\":\"sine\",\"amplitude\":1,\"period\":1}}")
numels_error_test(movingMeshInAModeWithout "motion: a moving mesh is solved by physics.model \"twoPhase\" only so far"
                  check ${base} ${heaving})

# Every key that needs no mesh is checked before the mesh is built (here the
# mesh cannot be built at all, so a test that reached it would report the mesh):
# the model's physics, schemes and solvers sections, each linear solver and
# each function object, by the specs the solver modes and plugins validate with.
set(noMesh "--set=mesh={\"type\":\"openfoam\",\"path\":\"nowhere\"}")
set(cavity ${PROJECT_SOURCE_DIR}/cases/cavity)
numels_error_test(physicsKeyCheckedBeforeTheMesh "physics: unknown key \"velocty\" for physics; did you mean \"velocity\""
                  check ${base} "--set=physics.velocty={\"type\":\"uniform\",\"value\":[1,0,0]}" ${noMesh})
numels_error_test(schemesKeyCheckedBeforeTheMesh "schemes: unknown key \"tme\" for schemes; did you mean \"time\""
                  check ${base} --set schemes.tme=Euler ${noMesh})
numels_error_test(solversKeyCheckedBeforeTheMesh "solvers: unknown key \"nOuterCorector\" .*did you mean \"nOuterCorrectors\""
                  check ${cavity} --set solvers.nOuterCorector=3 ${noMesh})
numels_error_test(linearSolverCheckedBeforeTheMesh "unknown linearSolver \"chlomod\"; did you mean \"cholmod\""
                  check ${cavity} --set solvers.p.type=chlomod ${noMesh})
numels_error_test(linearSolverKeyCheckedBeforeTheMesh "unknown key \"tolerence\" for pcg; did you mean \"tolerance\""
                  check ${cavity} "--set=solvers.p={\"type\":\"pcg\",\"tolerence\":1e-8}" ${noMesh})
numels_error_test(alphaSolverKeyCheckedBeforeTheMesh "solvers.alpha: unknown key \"tolerence\""
                  check ${base} "--set=solvers={\"alpha\":{\"tolerence\":1e-8}}" ${noMesh})
numels_error_test(functionCheckedBeforeTheMesh "unknown function \"probe\"; did you mean \"probes\""
                  check ${base} "--set=output.functions=[{\"type\":\"probe\",\"name\":\"p\"}]" ${noMesh})
numels_error_test(functionKeyCheckedBeforeTheMesh "output.functions\\[0\\]: unknown key \"feilds\" for probes; did you mean \"fields\""
                  check ${base} "--set=output.functions=[{\"type\":\"probes\",\"name\":\"p\",\"feilds\":[\"alpha\"],\"points\":[[0.5,0.5,0.05]]}]" ${noMesh})
numels_error_test(functionNamesCollide "output.functions\\[1\\].name: two function objects are named \"p1\""
                  check ${base} "--set=output.functions=[{\"type\":\"probes\",\"name\":\"p1\",\"fields\":[\"alpha\"],\"points\":[[0.5,0.5,0.05]]},{\"type\":\"lineSample\",\"name\":\"p1\",\"fields\":[\"alpha\"],\"start\":[0,0.5,0.05],\"end\":[1,0.5,0.05]}]")

# numels list SECTION for the sections whose keys depend on the model, and a
# plugin's listing shows how case.json writes it with its parameters.
add_test(NAME errors.listSchemesSection COMMAND ${expectSuccess}
         "  nonOrthogonalCorrection +one of +\"none\"" ${numels} list schemes)
add_test(NAME errors.listSolversSection COMMAND ${expectSuccess}
         "^model twoPhase, solvers.alpha:" ${numels} list solvers)
add_test(NAME errors.listPhysicsSection COMMAND ${expectSuccess} "  velocity +any +\\(required\\)"
         ${numels} list physics)
add_test(NAME errors.listSchemeShowsHowToWriteIt COMMAND ${expectSuccess}
         "schemes.convection.alpha: [{]\"type\":\"CICSAM\",\"kGamma\":1.0[}]" ${numels} list vof CICSAM)
add_test(NAME errors.listLongKeyKeepsItsColumns COMMAND ${expectSuccess} "  checkpointWallInterval +number +0.0 +s +wall time"
         ${numels} list output)
add_test(NAME errors.listSolversFamilyByCaseKey COMMAND ${expectSuccess} "linearSolver cholmod" ${numels} list solvers cholmod)
add_test(NAME errors.runHelpSaysSignals COMMAND ${expectSuccess} "130, 143 +stopped by SIGINT \\(Ctrl-C\\) or SIGTERM"
         ${numels} run --help)
set_tests_properties(errors.listSchemesSection errors.listSolversSection errors.listPhysicsSection
                     errors.listSchemeShowsHowToWriteIt errors.listLongKeyKeepsItsColumns
                     errors.listSolversFamilyByCaseKey errors.runHelpSaysSignals PROPERTIES LABELS "errors;quick")

# A function object named as one of the run's own files.
numels_error_test(functionNamedAsTheLog "the name \"log.txt\" is taken by the run's own output"
                  check ${base} "--set=output.functions=[{\"type\":\"lineSample\",\"name\":\"log.txt\",\"fields\":[\"alpha\"],\"start\":[0,0.5,0.05],\"end\":[1,0.5,0.05]}]")

# A body's input, each caught before any step (cases/floatingBox: one free box).
set(floatingBox ${PROJECT_SOURCE_DIR}/cases/floatingBox)
numels_error_test(bodyInertiaNotPositiveDefinite "bodies\\[0\\].inertia: expected a symmetric positive definite 3x3 matrix"
                  check ${floatingBox} "--set=bodies.0.inertia=[[1,0,0],[0,-1,0],[0,0,1]]")
numels_error_test(bodyMisspeltDof "bodies\\[0\\].motion.dof\\[0\\]: unknown degree of freedom \"heav\"; did you mean \"heave\""
                  check ${floatingBox} "--set=bodies.0.motion.dof=[\"heav\"]")
numels_error_test(bodyPatchMissing "bodies\\[0\\].patches\\[0\\]: the mesh has no patch \"hull\""
                  check ${floatingBox} "--set=bodies.0.patches=[\"hull\"]")
numels_error_test(bodyThrustTableOutOfOrder "thrust.table\\[2\\]: time 1 s is out of time order"
                  check ${floatingBox}
                  "--set=bodies.0.forces=[{\"type\":\"thruster\",\"point\":[0,0,0],\"angle\":0,\"thrust\":{\"table\":[[0,1],[2,3],[1,4]],\"interpolation\":\"step\"}}]")
numels_error_test(bodyDofFreeAndPrescribed "prescribed.heave: \"heave\" is both free \\(dof\\) and prescribed"
                  check ${floatingBox} "--set=bodies.0.motion.prescribed={\"heave\":{\"type\":\"constantVelocity\",\"velocity\":1}}")
numels_error_test(bodyPrescribedRotationBesideAFreeOne "prescribed.roll: a prescribed rotation needs every rotation prescribed or held; \"pitch\" is free"
                  check ${floatingBox} "--set=bodies.0.motion.prescribed={\"roll\":{\"type\":\"sine\",\"amplitude\":2,\"period\":1}}")
numels_error_test(bodyAndCaseMotion "motion: the mesh moves with the body: give its motion as bodies\\[0\\].motion"
                  check ${floatingBox} "--set=motion={\"type\":\"prescribed\"}")

# The torsional spring and damper and the timeSeries loads on a body: read and
# checked by `numels check` (a relative CSV file from the case folder).
set(forceFiles ${CMAKE_CURRENT_SOURCE_DIR}/forces)
add_test(NAME errors.bodyTorsionalAndTimeSeriesForcesAreValid
         COMMAND ${expectSuccess} "^Case OK" ${numels} check ${floatingBox}
                 "--set=bodies.0.forces=[{\"type\":\"torsionalSpring\",\"axis\":[0,1,0],\"frame\":\"body\",\"stiffness\":3},{\"type\":\"torsionalDamper\",\"axis\":[0,1,0],\"damping\":0.2},{\"type\":\"timeSeries\",\"file\":\"${forceFiles}/towline.csv\",\"frame\":\"body\"}]")
set_tests_properties(errors.bodyTorsionalAndTimeSeriesForcesAreValid PROPERTIES LABELS "errors;quick")
numels_error_test(bodyTimeSeriesMissingFile
                  "bodies\\[0\\]\\.forces\\[0\\]\\.file: cannot open \".*cases/floatingBox/loads/nothere\\.csv\" \\(a relative file is taken from the folder of .*cases/floatingBox/case\\.json\\)"
                  check ${floatingBox} "--set=bodies.0.forces=[{\"type\":\"timeSeries\",\"file\":\"loads/nothere.csv\"}]")
numels_error_test(bodyTimeSeriesOutOfOrder
                  "forces/outOfOrder\\.csv:4: time 0\\.25 s is out of time order \\(after 0\\.5 s on line 3\\)"
                  check ${floatingBox} "--set=bodies.0.forces=[{\"type\":\"timeSeries\",\"file\":\"${forceFiles}/outOfOrder.csv\"}]")
numels_error_test(bodyTorsionalSpringZeroAxis "bodies\\[0\\]\\.forces\\[0\\]\\.axis: expected a nonzero axis vector, found \\[0,0,0\\]"
                  check ${floatingBox} "--set=bodies.0.forces=[{\"type\":\"torsionalSpring\",\"axis\":[0,0,0],\"stiffness\":3}]")
# `numels list force` shows the new force models, and each its parameters.
add_test(NAME errors.listForcesShowsTorsionalAndTimeSeries COMMAND ${expectSuccess}
         "  timeSeries .*\n  torsionalDamper .*\n  torsionalSpring " ${numels} list force)
add_test(NAME errors.listTorsionalSpringParameters COMMAND ${expectSuccess}
         "  stiffness +number +\\(required\\) +N m/rad" ${numels} list force torsionalSpring)
add_test(NAME errors.listTimeSeriesParameters COMMAND ${expectSuccess}
         "  frame +one of +\"inertial\"" ${numels} list force timeSeries)
# A unit longer than the unit column's default ("N m s/rad") keeps a space before its description.
add_test(NAME errors.listLongUnitKeepsItsColumns COMMAND ${expectSuccess}
         "  damping +number +\\(required\\) +N m s/rad +torsional damping c" ${numels} list force torsionalDamper)
set_tests_properties(errors.listForcesShowsTorsionalAndTimeSeries errors.listTorsionalSpringParameters
                     errors.listTimeSeriesParameters errors.listLongUnitKeepsItsColumns PROPERTIES LABELS "errors;quick")

# Waves and zones (cases/waveTank: 0.4 m of water below still water).
set(waveTank ${PROJECT_SOURCE_DIR}/cases/waveTank)
numels_error_test(waveDeeperThanTheDomain "wave.depth: the wave's depth 0.6 m is deeper than the domain: its lowest point is 0.4 m below"
                  check ${waveTank} --set wave.depth=0.6)
numels_error_test(wavePeriodAndWavelengthDisagree "period 1.2 s and wavelength 2.51327 m contradict the dispersion relation"
                  check ${waveTank} --set wave.period=1.2)
numels_error_test(relaxationZoneOutsideTheMesh "zones.outlet: zone \"outlet\" holds no cell of the mesh"
                  check ${waveTank} "--set=zones.outlet.from=[30,0,0]" "--set=zones.outlet.to=[31,0,0]")
numels_error_test(waveInletWithoutAWave "waveAlpha needs a wave: add a \"wave\" section"
                  check ${PROJECT_SOURCE_DIR}/cases/stillWater --set boundary.walls.alpha=waveAlpha)
numels_error_test(waveInAModeWithoutAFreeSurface "wave: this section is solved by physics.model \"twoPhase\" only so far"
                  check ${base} "--set=wave={\"type\":\"airy\",\"height\":0.1,\"period\":1,\"depth\":1}")

# numels mesh: the hull mesher's grid and its hull written without solving.
add_test(NAME errors.meshCommandWritesTheGridAndTheHull
         COMMAND ${expectSuccess} "wrote .*/output/mesh/hull\\.stl \\([0-9]+ faces\\)" ${numels} mesh
                 ${PROJECT_SOURCE_DIR}/cases/wigley --set mesh.refinement=0.35)
set_tests_properties(errors.meshCommandWritesTheGridAndTheHull PROPERTIES LABELS "errors;quick")

# The hydrostatics function: a mass for the floating position needs its centre of gravity and the water's density.
numels_error_test(hydrostaticsMassWithoutDensity "output.functions\\[0\\].mass: a mass needs \"centreOfGravity\" and \"rho\""
                  check ${PROJECT_SOURCE_DIR}/cases/wigley --set mesh.refinement=0.35
                  "--set=output.functions=[{\"type\":\"hydrostatics\",\"name\":\"h\",\"patches\":[\"hull\"],\"mass\":177}]")
