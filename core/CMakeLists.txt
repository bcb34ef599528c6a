# rbc_core: what both solvers share (scene, units, lattice constants, physics written once).
# Header-only physics lives in core/<topic>/*.hpp; host-side code in core/<topic>/*.cpp.
file(GLOB_RECURSE RBC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(ZLIB REQUIRED)  # the membranes' .vtp snapshots (core/io/membrane_vtp.hpp)
add_library(rbc_core STATIC ${RBC_CORE_SOURCES})
target_include_directories(rbc_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rbc_core PUBLIC rbc_fp_policy Eigen3::Eigen tomlplusplus::tomlplusplus
                      FFTW3::fftw3 GSL::gsl OpenMP::OpenMP_CXX ZLIB::ZLIB)
target_compile_options(rbc_core PRIVATE -Wall -Wextra)
add_dependencies(rbc_core rbc_build_info)  # core/build_info.cpp includes the generated header
target_include_directories(rbc_core PRIVATE ${PROJECT_BINARY_DIR}/generated)
