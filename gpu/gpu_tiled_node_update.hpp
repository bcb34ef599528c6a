#pragma once
// The node update by tiles (host header: no CUDA types; the logic is core/ibm/velocity_box.hpp):
// X_m <- advance_position(X_m) on the frozen field, as GpuImmersedBoundary::advance, but one
// block per 8^3 tile moves the tile's own markers (found through the bins of the tiled
// spreading of the same positions) and interpolates from a shared-memory copy of the velocity
// around the tile. Nodes outside the box (a stage moved by a lattice spacing or more) are read
// from the global field: the same doubles, so the same bits in every case.
#include <memory>

#include "core/ibm/node_update.hpp"
#include "core/lbm/fluid_solver.hpp"
#include "core/lbm/grid.hpp"
#include "core/vec3.hpp"
#include "gpu/gpu_tiled_spreading.hpp"

namespace rbc::gpu {

class GpuTiledNodeUpdate {
 public:
  explicit GpuTiledNodeUpdate(const Grid& g);
  ~GpuTiledNodeUpdate();
  GpuTiledNodeUpdate(const GpuTiledNodeUpdate&) = delete;
  GpuTiledNodeUpdate& operator=(const GpuTiledNodeUpdate&) = delete;

  // d_u: packed velocity (nodes); d_X: the bins.M markers that the last spread() binned (their
  // positions unchanged since). Asynchronous.
  void advance(const Vec3* d_u, WallSpeeds walls, ibm::NodeIntegrator integrator, double dt, Vec3* d_X,
               const GpuTiledSpreader::Bins& bins);

  // Threads per tile block, 128 (default) or 256 (a benchmark switch; same results).
  void set_block_threads(int n);

 private:
  Grid g_;
  int threads_ = 128;
};

}  // namespace rbc::gpu
