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
//                   the per-cell results come back and are combined by the reference's code.
// Same orchestration and scalings as reference::CellSystem, so the verification build gives
// the reference's time series bit for bit (verification/gpu/test_gpu_coupled.cpp).
// The markers are checked against the channel after every node update, as in the reference.
#include <memory>
#include <string>
#include <vector>

#include "core/run/cell_stages.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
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

class DeviceCellSystem final : public run::CellStages {
 public:
  DeviceCellSystem(const scene::Scene& s, const LatticeUnits& u);
  ~DeviceCellSystem() override;

  void start(FluidSolver& fluid) override;
  void spread_forces(FluidSolver& fluid) override;
  void advect(FluidSolver& fluid, const WallSpeeds& walls) override;
  bool update_viscosity(FluidSolver& fluid) override;
  run::CellObservables observe(FluidSolver& fluid, const WallSpeeds& walls) override;
  WallExchange wall_force() const override;  // downloads the per-marker forces (synchronises)
  bool has_viscosity_contrast() const override;
  std::vector<std::string> stage_lines() const override;
  double indicator_updates() const override;
  std::vector<Vec3> node_positions() const override { return nodes(); }
  // Velocities interpolated on the device; positions and velocities downloaded (synchronises).
  membrane::MembraneSnapshot membrane_snapshot(FluidSolver& fluid, const WallSpeeds& walls) override;
  void save_state(FluidSolver& fluid, std::ostream& out) override;
  void restore_state(FluidSolver& fluid, std::istream& in) override;

  int num_cells() const;
  int num_markers() const;
  std::vector<Vec3> nodes() const;  // downloads (synchronises)

  // The spreading (gpu.spreading sets it from the scene; all add in fixed point and give the
  // same field): integer atomics, or the tiles of gpu/gpu_tiled_spreading.hpp, else the sorted
  // gather. Tiles win over both at phi = 0.41 (docs/gpu.md).
  void set_atomic_spreading(bool on);
  void set_tiled_spreading(bool on);
  // Benchmark switches (same results either way): the tiles' shared accumulator, and their
  // work over the threads (GpuTiledSpreader::set_scatter_mapping).
  void set_shared_accumulator(SharedAccumulator a);
  void set_scatter_mapping(TileScatterMapping m);
  void set_tile_edge(int edge);  // GpuTiledSpreader::set_tile_edge
  void set_stage_timing(bool on);  // CUDA events around each stage
  // CUDA events around the phases inside the active spreader (sorted gather or tiles; the atomic
  // path has one phase, the stage itself); totals since the call that switched them on.
  void set_spreading_phase_timing(bool on);
  std::vector<SpreadPhase> spreading_phase_times() const;  // synchronises
  CellStageTimes stage_times() const;  // synchronises

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace rbc::gpu
