# End-to-end rheology checks: a cell-free SAOS run through the run contract,
# analysed with the rheology analysis of core/analysis (docs/method/04) against the Stokes layer (test_newtonian_saos.cpp), and the
# command-line interfaces external checks use: `rbcrheo analyze` and `rbcrheo mesh`, exit codes
# and JSON fields (test_cli_analysis.cpp). All quick (seconds).
rbc_add_test(test_rheology_e2e SOURCES test_newtonian_saos.cpp test_cli_analysis.cpp test_signal_quality.cpp)
target_compile_definitions(test_rheology_e2e PRIVATE RBCRHEO_EXE="$<TARGET_FILE:rbcrheo>"
                           RBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_rheology_e2e rbcrheo)

# scripts/sweep.py (docs/sweeps.md): the plan and the job-array task's run / resume / done choice
# with a fake rbcrheo, the requeue near the time limit, malformed lists (exit 2), and a local run +
# analyze of two tiny cell-free cases. Debian's /usr/bin/python3 (docs/decisions.md, 13). Quick.
foreach(t PlanWritesOneArrayTaskPerCase TaskRunsResumesOrSkips TaskRequeuesNearTimeLimit MalformedListExitsTwo
          LocalRunThenAnalyze)
  add_test(NAME SweepScript.${t} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_script.py
                                         $<TARGET_FILE:rbcrheo> SweepScript.test${t})
  set_tests_properties(SweepScript.${t} PROPERTIES LABELS quick TIMEOUT 60)
endforeach()

# scripts/rheology_cost.py (docs/rheology-accuracy.md sec. 2): errors against the capsule SAOS theory, cost per
# unit strain and the Pareto front, on run directories whose answers are known by construction. Quick.
foreach(t ExactRunHasNoError KnownErrors ParetoFront ScriptWritesCsvWithTheFront)
  add_test(NAME RheologyCostScript.${t} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_rheology_cost_script.py
                                                RheologyCost.test${t})
  set_tests_properties(RheologyCostScript.${t} PROPERTIES LABELS quick TIMEOUT 60)
endforeach()

# scripts/stresslet_split.py (docs/rheology-accuracy.md sec. 1): the theory's split of [eta*] into the stresslet's
# membrane and viscosity-contrast terms, and the phasors read from a run, on run directories known by construction. Quick.
foreach(t TheorySplitAddsUpAndHasItsLimits RecoversKnownPhasors RunWithoutTheColumnsExitsTwo)
  add_test(NAME StressletSplitScript.${t} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_stresslet_split_script.py
                                                  StressletSplit.test${t})
  set_tests_properties(StressletSplitScript.${t} PROPERTIES LABELS quick TIMEOUT 60)
endforeach()

# scripts/rbc_resolution.py (docs/rheology-accuracy.md sec. 1): the two-point extrapolation in 1/a0 over the
# fine-mesh runs, on rows made from a known limit. Quick.
foreach(t RecoversAKnownLimit NoFitFromOneResolution)
  add_test(NAME RbcResolutionScript.${t} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_rbc_resolution_script.py
                                                 RbcResolution.test${t})
  set_tests_properties(RbcResolutionScript.${t} PROPERTIES LABELS quick TIMEOUT 60)
endforeach()
