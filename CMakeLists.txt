cmake_minimum_required(VERSION 3.25)
project(rbcrheo VERSION 0.1.0 LANGUAGES CXX)

# ---- options ---------------------------------------------------------------
option(RBC_VERIFY "Verification build: -ffp-contract=off / --fmad=false, fixed-order reductions (principle 2, docs/decisions.md)" OFF)
option(RBC_ENABLE_CUDA "Build gpu/ when a CUDA compiler is found" ON)
option(BUILD_TESTING "Build the tests (verification/) and the benchmarks (benchmarks/)" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# ---- dependencies (all through find_package) --------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(FFTW3 REQUIRED)          # cmake/FindFFTW3.cmake (Debian ships no config)
find_package(GSL REQUIRED)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
endif()
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)

# ---- floating-point policy --------------------------------------------------
# Host: never contract a*b+c into an FMA in the verification build, so that the
# host and device evaluate the same core/ expressions with the same roundings.
# The reference is the oracle, so the host never contracts in any build; the
# verification build additionally turns off device FMA (gpu/CMakeLists.txt).
add_library(rbc_fp_policy INTERFACE)
target_compile_options(rbc_fp_policy INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>
                       $<$<COMPILE_LANGUAGE:CXX>:-Wno-psabi>)  # SIMD packs are inline-only
if(RBC_VERIFY)
  target_compile_definitions(rbc_fp_policy INTERFACE RBC_VERIFY=1)
endif()

# ---- CUDA (optional) ----------------------------------------------------------
set(RBC_HAVE_CUDA OFF)
if(RBC_ENABLE_CUDA)
  # nvcc from CMAKE_CUDA_COMPILER or CUDACXX if given, else PATH, CUDA_HOME, CUDA_PATH or the
  # toolkit's usual prefix.
  if(NOT CMAKE_CUDA_COMPILER AND NOT DEFINED ENV{CUDACXX})
    find_program(RBC_NVCC nvcc HINTS ENV CUDA_HOME ENV CUDA_PATH PATH_SUFFIXES bin PATHS /usr/local/cuda/bin)
    if(RBC_NVCC)
      set(CMAKE_CUDA_COMPILER ${RBC_NVCC})
    endif()
  endif()
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)  # -DCMAKE_CUDA_ARCHITECTURES=80;90 etc. to choose
      set(CMAKE_CUDA_ARCHITECTURES 90)   # Hopper (H100/H200): -arch=sm_90
    endif()
    enable_language(CUDA)
    set(CMAKE_CUDA_STANDARD 17)
    set(RBC_HAVE_CUDA ON)
  else()
    message(STATUS "rbcrheo: no CUDA compiler found; gpu/ is not built")
  endif()
endif()

if(BUILD_TESTING)
  enable_testing()
  include(GoogleTest)
endif()

# ---- build provenance (core/build_info.hpp): regenerated at every build ----------
set(RBC_CUDA_VERSION_TEXT "none (gpu/ not built)")
if(RBC_HAVE_CUDA)
  set(RBC_CUDA_VERSION_TEXT "${CMAKE_CUDA_COMPILER_ID} ${CMAKE_CUDA_COMPILER_VERSION}, sm_${CMAKE_CUDA_ARCHITECTURES}")
endif()
add_custom_target(rbc_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${PROJECT_BINARY_DIR}/generated/rbc_build_info.hpp
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DVERIFY=${RBC_VERIFY}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" "-DCUDA=${RBC_CUDA_VERSION_TEXT}"
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${PROJECT_BINARY_DIR}/generated/rbc_build_info.hpp
  COMMENT "build provenance (git describe)" VERBATIM)

add_subdirectory(core)
add_subdirectory(reference)
# The fast CPU backend (derived from the reference, same bits) needs x86-64 target clones.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  add_subdirectory(cpu)
  set(RBC_HAVE_FAST_CPU ON)
endif()
if(RBC_HAVE_CUDA)
  add_subdirectory(gpu)
endif()
add_subdirectory(apps)
if(BUILD_TESTING)
  add_subdirectory(verification)
  add_subdirectory(benchmarks)
endif()

message(STATUS "rbcrheo: CUDA=${RBC_HAVE_CUDA} verify=${RBC_VERIFY} build=${CMAKE_BUILD_TYPE}")
