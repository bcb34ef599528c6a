# GoogleTest suites. Each sub-folder holds one CMakeLists.txt that calls rbc_add_test().
# Labels: quick (seconds, CI), long (on demand), gpu (needs a GPU; skips with a message without one).
function(rbc_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE rbc_reference GTest::gtest GTest::gtest_main ${T_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  # Tests whose suite or name contains "Long" are labelled long, the rest quick.
  gtest_discover_tests(${name} TEST_FILTER "-*Long*" PROPERTIES LABELS quick DISCOVERY_TIMEOUT 60)
  gtest_discover_tests(${name} TEST_FILTER "*Long*" PROPERTIES LABELS long DISCOVERY_TIMEOUT 60)
endfunction()

set(RBC_TEST_SUBDIRS "" CACHE STRING "build only these verification sub-folders (developer convenience; empty: all)")
set(RBC_TEST_DIRS analysis analytic cells coupling cpu gpu ibm lbm membrane memory reliability rheology)
foreach(sub ${RBC_TEST_DIRS})
  set(dir ${CMAKE_CURRENT_SOURCE_DIR}/${sub})
  if(RBC_TEST_SUBDIRS AND NOT sub IN_LIST RBC_TEST_SUBDIRS)
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
