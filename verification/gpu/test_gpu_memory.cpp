// The device estimate of core/memory/memory_model.hpp (docs/memory.md) against cudaMemGetInfo,
// measured as benchmarks/bench_gpu_coupled.cu measures it: free memory before the solver, and
// after the coupled stages have run their first steps (every lazily sized buffer allocated).
// Skips with the reason on a machine without a GPU.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "core/memory/memory_model.hpp"
#include "core/run/run_driver.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "gpu/device_cell_system.hpp"
#include "gpu/gpu_lbm_solver.hpp"
#include "verification/gpu/gpu_test_util.hpp"

using namespace rbc;

namespace {

// cudaMalloc and cudaFree are synchronous: the free memory is up to date without a device sync.
double free_bytes() { return static_cast<double>(gpu::device_memory().free); }

// Device bytes of a scene's solver (and its cells, with a few coupled steps in the driver's order).
double measured_device_bytes(const scene::Scene& s, const LatticeUnits& u) {
  const double before = free_bytes();
  double after = 0;
  {
    auto fluid = gpu::make_lbm_solver(u.grid, u.tau0);
    run::initialise_at_rest(*fluid);
    std::unique_ptr<gpu::DeviceCellSystem> cells;
    if (s.has_cells()) {
      cells = std::make_unique<gpu::DeviceCellSystem>(s, u);
      cells->start(*fluid);
    }
    const WallSpeeds walls{0.01, -0.01};
    for (int n = 0; n < 3; ++n) {
      if (cells) cells->spread_forces(*fluid);
      fluid->step(walls);
      if (cells) {
        cells->advect(*fluid, walls);
        cells->update_viscosity(*fluid);
      }
    }
    after = free_bytes();
  }
  return before - after;
}

// 5%: the brief's bound for the model; the figures come from one H100 measurement of the dense
// scene (docs/gpu-performance.md, "Memory"), and cudaMemGetInfo counts in pages of 2 MiB.
void expect_device_estimate(const char* name, const char* toml) {
  const auto s = scene::load_scene_text(toml, name);
  const auto u = derive_units(s);
  const double estimate = memory::device_memory_estimate(s, u).total;
  const double used = measured_device_bytes(s, u);
  std::printf("[ memory   ] %s on %s: device estimate %.1f MB, cudaMemGetInfo %.1f MB, %+.2f%%\n", name,
              gpu::device_description().c_str(), estimate * 1e-6, used * 1e-6, 100 * (estimate / used - 1));
  EXPECT_NEAR(estimate, used, 0.05 * used);
}

}  // namespace

// Cell-free, 128 x 80 x 128 nodes: 304.6 B per node.
TEST(GpuMemory, CellFreeDeviceEstimateMatchesCudaMemGetInfo) {
  RBC_REQUIRE_GPU();
  expect_device_estimate("cell-free", "[domain]\na0_nodes = 8\nH = 10.0\nLx = 16.0\nLz = 16.0\n[output]\nvtk = false\n");
}

// The scene the figures were measured on (benchmarks/bench_gpu_coupled.cu): phi = 0.41 RBCs at
// a0 = 16, level 4, lambda = 5, tiled spreading.
TEST(GpuMemory, DenseSuspensionDeviceEstimateMatchesCudaMemGetInfo) {
  RBC_REQUIRE_GPU();
  expect_device_estimate("phi = 0.41",
                         "[domain]\na0_nodes = 16\nH = 10.0\nLx = 16.0\nLz = 16.0\n[shear]\nf_in = 1.0\nt_end = 1.0\n"
                         "[cells]\nphi = 0.41\nshape = \"rbc\"\nmesh_level = 4\nlaw = \"skalak\"\nC = 100.0\n"
                         "lambda = 5.0\n[output]\nvtk = false\n");
}
