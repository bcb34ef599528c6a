# rbc_core: what both solvers share (scene, units, lattice constants, physics written once).
# Header-only physics lives in core/<topic>/*.hpp; host-side code in core/<topic>/*.cpp.
# Sources listed, one line per folder (a new file is added here).
set(RBC_CORE_SOURCES
  analysis/analysis_report.cpp analysis/csv_table.cpp analysis/dft_phase.cpp analysis/frequency_estimate.cpp
  analysis/harmonics.cpp analysis/power_law_fit.cpp analysis/rheology_analysis.cpp
  analysis/seen_shear_rate.cpp analysis/signal_quality.cpp analysis/table_comparison.cpp
  analysis/transient_detection.cpp analysis/uniform_resample.cpp
  build_info.cpp
  cells/axisymmetric_distance.cpp cells/cell_placement.cpp cells/cell_setup.cpp cells/cells_initial.cpp
  cells/equivalent_ellipsoid.cpp cells/packing_check.cpp cells/packing_geometry.cpp cells/parallel_body.cpp
  cells/random_packing.cpp cells/sphere_tree.cpp cells/suspension_summary.cpp cells/wall_layer.cpp
  io/append_file.cpp io/atomic_file.cpp io/checked_file.cpp io/crc32c.cpp io/membrane_vtp.cpp
  io/vtk_writer.cpp
  lbm/fluid_solver.cpp lbm/host_fluid_solver.cpp
  membrane/evans_fung.cpp membrane/icosphere.cpp membrane/membrane_reference.cpp
  membrane/membrane_snapshot.cpp membrane/mesh_order.cpp membrane/mesh_quality.cpp membrane/mesh_topology.cpp
  membrane/mesh_vtp.cpp
  memory/available_memory.cpp memory/gpu_time_estimate.cpp memory/memory_check.cpp memory/memory_model.cpp
  run/cell_settings.cpp run/cell_stepper.cpp run/checkpoint.cpp run/instability.cpp run/progress_line.cpp
  run/provenance.cpp run/quality_output.cpp run/resume_state.cpp run/rheology_output.cpp
  run/run_directory.cpp run/run_driver.cpp run/stage_plan.cpp run/stop_signal.cpp run/summary_json.cpp
  run/velocity_profile.cpp run/vtk_snapshot.cpp run/wall_layer_output.cpp
  scene/scene.cpp scene/scene_schema.cpp scene/units.cpp)
find_package(ZLIB REQUIRED)  # the membranes' .vtp snapshots (core/io/membrane_vtp.hpp)
add_library(rbc_core STATIC ${RBC_CORE_SOURCES})
target_include_directories(rbc_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rbc_core PUBLIC rbc_fp_policy Eigen3::Eigen tomlplusplus::tomlplusplus
                      FFTW3::fftw3 GSL::gsl OpenMP::OpenMP_CXX ZLIB::ZLIB)
target_compile_options(rbc_core PRIVATE -Wall -Wextra)
add_dependencies(rbc_core rbc_build_info)  # core/build_info.cpp includes the generated header
target_include_directories(rbc_core PRIVATE ${PROJECT_BINARY_DIR}/generated)
