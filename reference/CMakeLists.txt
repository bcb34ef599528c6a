# rbc_reference: the readable OpenMP solver (plain loops that call core/ physics).
add_library(rbc_reference STATIC
  cell_observables.cpp cell_system.cpp coupling_points.cpp ibm_interpolation.cpp ibm_node_update.cpp ibm_spreading.cpp
  interior_indicator.cpp lbm_solver.cpp membrane_forces.cpp membrane_volume.cpp)
target_link_libraries(rbc_reference PUBLIC rbc_core OpenMP::OpenMP_CXX)
target_compile_options(rbc_reference PRIVATE -Wall -Wextra)
