# The memory model and check of docs/memory.md: the bytes per node against the arrays the code
# allocates, the readers of /proc and the cgroup files on fixtures, the check's verdicts; through
# the command line, a scene too large refused before anything is allocated (exit 2, nothing
# written), the 10% warning, an allocation that fails anyway (exit 1, no file left), and the
# estimate within 5% of the peak resident memory of three short runs; the GPU time estimate's
# figures against data/perf/gpu_step_model.csv and its formula. All quick (seconds).
rbc_add_test(test_memory SOURCES test_memory_model.cpp test_available_memory.cpp test_memory_cli.cpp
             test_gpu_time_estimate.cpp)
target_compile_definitions(test_memory PRIVATE RBCRHEO_EXE="$<TARGET_FILE:rbcrheo>" RBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_memory rbcrheo)

# scripts/gpu_time_to_solution.py (docs/gpu-performance.md, "Time to solution"): the step-time model on the
# default scene's counts against the formula by hand, and a refused scene reported. Quick.
foreach(t StepTimeIsTheModelOnTheScenesCounts ARefusedSceneIsReportedNotTimed ARunFasterThanItsPartsIsRefused)
  add_test(NAME TimeToSolutionScript.${t} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_time_to_solution_script.py
                                                  $<TARGET_FILE:rbcrheo> TimeToSolution.test${t})
  set_tests_properties(TimeToSolutionScript.${t} PROPERTIES LABELS quick TIMEOUT 120)
endforeach()
