# GPU-vs-reference cross-checks. Built whenever CUDA is; on a machine without a GPU every test
# skips with a message (ctest reports them as skipped); with a GPU none skips.
#  - label gpu:   one ctest entry per GoogleTest case (scripts/gpu-check runs these)
#  - label quick: the whole suite as one entry, so CI (no GPU) shows the skip message
if(NOT RBC_HAVE_CUDA)
  return()
endif()
add_executable(test_gpu test_gpu_coupled.cpp test_gpu_ibm.cpp test_gpu_indicator.cpp test_gpu_lbm.cpp
  test_gpu_membrane.cpp test_gpu_memory.cpp test_gpu_observables.cpp test_gpu_vtk.cpp)
target_link_libraries(test_gpu PRIVATE rbc_gpu rbc_reference GTest::gtest GTest::gtest_main)
target_include_directories(test_gpu PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(test_gpu PROPERTIES LABELS gpu DISCOVERY_TIMEOUT 60)
add_test(NAME GpuSuite.AllCrossChecks COMMAND test_gpu)
set_tests_properties(GpuSuite.AllCrossChecks PROPERTIES LABELS "quick" SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
