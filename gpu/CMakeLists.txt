# rbc_gpu: the CUDA solver. Kernels call the same core/ physics as reference/.
# Verification build (RBC_VERIFY=ON): --fmad=false, so device arithmetic rounds exactly like
# the host's (-ffp-contract=off) and GPU == reference to 0 ULP (docs/gpu.md).
add_library(rbc_gpu STATIC
  device_cell_system.cu device_fixed_scale.cu gpu_ibm.cu gpu_indicator.cu gpu_lbm_solver.cu gpu_membrane.cu
  gpu_coupling_points.cu gpu_observables.cu gpu_tiled_spreading.cu)
target_link_libraries(rbc_gpu PUBLIC rbc_core)
target_include_directories(rbc_gpu PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(rbc_gpu PUBLIC RBC_HAVE_CUDA=1)
set_target_properties(rbc_gpu PROPERTIES CUDA_SEPARABLE_COMPILATION OFF POSITION_INDEPENDENT_CODE ON)
target_compile_options(rbc_gpu PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:-Xptxas=-v --resource-usage -lineinfo -Xcompiler=-ffp-contract=off>)
if(RBC_VERIFY)
  target_compile_options(rbc_gpu PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--fmad=false>)
endif()
find_package(CUDAToolkit REQUIRED)
target_link_libraries(rbc_gpu PUBLIC CUDA::cudart)
