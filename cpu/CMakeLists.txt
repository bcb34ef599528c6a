# rbc_cpu: the fast CPU backend, derived from the reference and equal to it bit for bit
# (verification/cpu/): row buffers, software prefetch, SIMD packs in GCC target clones and
# non-temporal stores. x86-64 only; elsewhere the reference is the CPU backend.
add_library(rbc_cpu STATIC fast_lbm_solver.cpp row_collision.cpp gather_spreading.cpp)
target_link_libraries(rbc_cpu PUBLIC rbc_reference OpenMP::OpenMP_CXX)
target_include_directories(rbc_cpu PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(rbc_cpu PRIVATE -Wall -Wextra)
target_compile_definitions(rbc_cpu PUBLIC RBC_HAVE_FAST_CPU=1)
