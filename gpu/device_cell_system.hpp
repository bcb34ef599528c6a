#pragma once
// The GPU cell stages: every per-step stage runs on the device on the GPU fluid's own
// arrays (gpu::DeviceFluid), with no host copy per step:
//   spread_forces   x/a0 -> membrane forces (gpu_membrane) -> F = Gs a0 f -> sorted-gather
//                   spreading into the fluid's device force field (gpu_ibm)
//   advect          RK4 / Euler node update on the fluid's device velocity, volume projection
//   update_viscosity  the largest node displacement since the last rebuild (device reduction,
//                   one value per block back to the host); when it passes the bound, the
//                   indicator and the tau field are rebuilt on the device (gpu_indicator)
//   observe         (at sample times) node velocities interpolated on the device; stresslets,
//                   volume moments and tension sums per cell on the device (gpu_observables);
//                   the per-cell results come back and cells::combine_cells sums them.
// The orchestration, the scalings and the checkpoint records are run::CellStepper's
// (core/run/cell_stepper.hpp), as for reference::CellSystem, so the verification build gives
// the reference's time series bit for bit (verification/gpu/test_gpu_coupled.cpp).
// The markers are checked against the channel after every node update, as in the reference.
#include <memory>
#include <string>
#include <vector>

#include "core/run/cell_stepper.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "gpu/gpu_ibm.hpp"
#include "gpu/gpu_tiled_spreading.hpp"

namespace rbc::gpu {

// Accumulated device time per stage [ms] (CUDA events), when timing is on.
// One phase of the spreading stage (CUDA events; the active spreader's phases).
struct SpreadPhase {
  std::string name;
  double ms = 0;
};

struct CellStageTimes {
  double membrane = 0, spreading = 0, node_update = 0, volume = 0, viscosity = 0;
  long long steps = 0;  // spread_forces calls timed
};

class DeviceCellSystem final : public run::CellStepper {
 public:
  DeviceCellSystem(const scene::Scene& s, const LatticeUnits& u);
  ~DeviceCellSystem() override;

  WallExchange wall_force() const override;  // downloads the per-marker forces (synchronises)
  std::vector<Vec3> node_positions() const override { return nodes(); }
  std::vector<double> indicator_field() const override;  // downloads (synchronises)

  int num_cells() const;
  int num_markers() const;
  std::vector<Vec3> nodes() const;  // downloads (synchronises)

  // The spreading (gpu.spreading sets it from the scene; all add in fixed point and give the
  // same field): integer atomics, or the tiles of gpu/gpu_tiled_spreading.hpp, else the sorted
  // gather. Tiles win over both at phi = 0.41 (docs/gpu-performance.md).
  void set_atomic_spreading(bool on);
  void set_tiled_spreading(bool on);
  // Benchmark switches (same results either way): the tiles' shared accumulator, and their
  // work over the threads (GpuTiledSpreader::set_scatter_mapping).
  void set_shared_accumulator(SharedAccumulator a);
  void set_scatter_mapping(TileScatterMapping m);
  void set_tile_edge(int edge);  // GpuTiledSpreader::set_tile_edge
  void set_node_update_blocks(int blocks_per_sm);  // GpuImmersedBoundary::set_node_update_blocks
  void set_velocity_loads(GpuImmersedBoundary::VelocityLoads loads);  // GpuImmersedBoundary::set_velocity_loads
  void set_stage_timing(bool on);  // CUDA events around each stage
  // CUDA events around the phases inside the active spreader (sorted gather or tiles; the atomic
  // path has one phase, the stage itself); totals since the call that switched them on.
  void set_spreading_phase_timing(bool on);
  std::vector<SpreadPhase> spreading_phase_times() const;  // synchronises
  CellStageTimes stage_times() const;  // synchronises

 private:
  // run::CellStepper's primitives on the device. Each stage is timed by CUDA events when
  // set_stage_timing is on; what synchronises with the host is said.
  void attach(FluidSolver& fluid) override;  // throws unless fluid is the gpu solver
  void membrane_forces(double x_scale, double F_scale) override;  // scale, gpu_membrane, scale
  void spread(FluidSolver& fluid) override;  // tiles, atomics or sorted gather (all fixed point)
  void move_nodes(FluidSolver& fluid, const WallSpeeds& walls, ibm::NodeIntegrator integrator, double dt) override;
  void project_volumes(double x_scale, double X_scale) override;  // one block per cell
  void check_markers() override;     // 4 bytes back: the first marker outside, if any
  double max_displacement() override;  // a device reduction, 8 bytes back
  void rebuild_viscosity(FluidSolver& fluid, IndicatorFrom from) override;
  // Per-cell sums on the device, combined on the host (cells::combine_cells; synchronises).
  run::CellObservables summarize(FluidSolver& fluid, const WallSpeeds& walls,
                                 const cells::ObservableScales& k) override;
  // Velocities interpolated on the device; positions and velocities downloaded (synchronises).
  membrane::MembraneSnapshot snapshot(FluidSolver& fluid, const WallSpeeds& walls, double a0) override;
  std::size_t marker_count() const override;
  std::vector<Vec3> indicator_positions() const override;         // downloads
  std::vector<double> spread_field(FluidSolver& fluid) const override;  // downloads
  void load_state(FluidSolver& fluid, std::vector<Vec3> X, std::vector<Vec3> X_ind,
                  std::vector<double> field) override;  // uploads; the next spread clears the whole field

  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace rbc::gpu
