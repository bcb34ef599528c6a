#pragma once
// Tiled gather spreading (host header: no CUDA types). EXPERIMENTAL: written for the issue-7
// throughput target and compiled, but not yet run on a GPU; the coupled solver keeps using
// GpuImmersedBoundary::spread until verification/gpu/test_gpu_tiled_spreading.cpp passes.
//
// The same sum as reference::ForceSpreader, f(x_n) = sum over the node's stencil entries in
// ascending slot 64 m + k of D F_m (core/ibm/marker_stencil.hpp), without sorting the 64 M
// contributions:
//   1. per marker: its stencil (first node and weights per axis) and its home tile, the 4^3 tile
//      of the lattice holding the stencil's lowest node (x, z wrapped, y after the wall mirror);
//   2. markers sorted by home tile (stable radix sort of M keys: ascending m within a tile);
//   3. the active tiles: those within two tiles of a home tile;
//   4. one block per active tile, one thread per node: the candidate markers are those of the
//      home tiles up to two tiles below in each axis (a 4-wide stencil reaches at most two tiles
//      further); the block sorts their indices ascending in shared memory, then every thread walks
//      them in that order and adds D F_m for each of its stencil entries in ascending k.
// Work: a radix sort of M keys plus O(candidates x 64) per active tile. DRAM traffic: about 300 B
// per marker (stencil 112 B written and read, sort keys) plus 24 B per active node, instead of
// about 4.9 kB per marker for the contribution sort (docs/gpu.md); the candidates' stencils are
// re-read by up to 27 tiles, mostly from L2.
#include <memory>
#include <vector>

#include "core/lbm/grid.hpp"
#include "core/vec3.hpp"

namespace rbc::gpu {

class GpuTiledSpreader {
 public:
  explicit GpuTiledSpreader(const Grid& g);
  ~GpuTiledSpreader();
  GpuTiledSpreader(const GpuTiledSpreader&) = delete;
  GpuTiledSpreader& operator=(const GpuTiledSpreader&) = delete;

  // d_field (SoA, 3 * nodes) = spread of d_F at d_X. The nodes of the previous call's active
  // tiles are zeroed first (the first call zeroes the whole field); the caller promises nothing
  // else wrote to the field since. Synchronises once (the number of active tiles).
  void spread(const Vec3* d_X, const Vec3* d_F, int M, double* d_field);

  // Host wrapper (tests): field resized to 3 * nodes, whole field zeroed first.
  void spread_forces(const std::vector<Vec3>& X, const std::vector<Vec3>& F, std::vector<double>& field);

  static constexpr int kTile = 4;            // nodes per tile edge
  static constexpr int kMaxCandidates = 2048;  // per tile, sorted in shared memory

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace rbc::gpu
