#pragma once
// The fluid and the cell stages of one backend for a scene (gpu.precision included), the fluid at rest: what the GPU
// cross-checks run the same scene on, once on the reference and once on the device.
#include <memory>

#include "core/run/run_driver.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "gpu/device_cell_system.hpp"
#include "gpu/gpu_lbm_solver.hpp"
#include "reference/cell_system.hpp"
#include "reference/lbm_solver.hpp"

namespace rbc::test {

struct CoupledBackend {
  std::unique_ptr<FluidSolver> solver;
  std::unique_ptr<run::CellStages> cells;
};

inline CoupledBackend make_coupled_backend(bool gpu, const scene::Scene& s, const LatticeUnits& u) {
  CoupledBackend b;
  if (gpu) {
    b.solver = gpu::make_lbm_solver(u.grid, u.tau0, gpu::storage_for_precision(s.precision));
    b.cells = std::make_unique<gpu::DeviceCellSystem>(s, u);
  } else {
    b.solver = std::make_unique<reference::LbmSolver>(u.grid, u.tau0);
    b.cells = std::make_unique<reference::CellSystem>(s, u);
  }
  run::initialise_at_rest(*b.solver);
  return b;
}

}  // namespace rbc::test
