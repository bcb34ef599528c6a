rbc_add_test(test_lbm SOURCES
  test_moments.cpp test_conservation.cpp test_couette.cpp test_poiseuille.cpp
  test_stokes_layer.cpp test_trt.cpp test_bgk_shifted.cpp)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_scene.cpp)
rbc_add_test(test_scene SOURCES test_scene.cpp test_cli.cpp test_cli_vtk.cpp)
target_compile_definitions(test_scene PRIVATE RBCRHEO_EXE="$<TARGET_FILE:rbcrheo>"
                           RBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_scene rbcrheo)
endif()
