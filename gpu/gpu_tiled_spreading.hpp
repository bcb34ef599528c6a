#pragma once
// Tiled gather spreading (host header: no CUDA types): the sum of reference::ForceSpreader,
// f(x_n) = sum over the node's stencil entries in ascending slot 64 m + k of D F_m
// (core/ibm/marker_stencil.hpp), without sorting the 64 M contributions
// (core/ibm/tiled_gather.hpp holds the logic, host and device):
//   1. per marker: its stencil (first node and weights per axis) and its bin, the first node;
//      the 4^3 tiles its stencil touches are marked active;
//   2. markers sorted by bin (stable radix sort of M keys: ascending m within a bin);
//   3. nodes of tiles active at the previous call but not now are zeroed;
//   4. one block per active tile, one thread per node: the candidates are the markers of the
//      up to 4 x 6 x 4 bins that can reach the node; the thread sums their entries at the node
//      in ascending slot (gather_node_from_bins).
// Work: a radix sort of M keys plus O(64 bins + entries) per active node. DRAM traffic: about
// 150 B per marker (stencil and sort keys) plus 24 B per active node and 8 B per bin; the
// reference's radix sort of the 64 M contributions moved about 4.9 kB per marker (docs/gpu.md).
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

  // d_field (SoA, 3 * nodes) = spread of d_F at d_X. Only the nodes of the active tiles of this
  // call and the previous one are written (the first call zeroes the whole field); the caller
  // promises nothing else wrote to the field since. Asynchronous (no host synchronisation).
  void spread(const Vec3* d_X, const Vec3* d_F, int M, double* d_field);

  // CUDA events around the phases of spread() (benchmarks): total ms per phase since
  // set_phase_timing(true); phase_times synchronises.
  struct Phase {
    const char* name;
    double ms;
  };
  void set_phase_timing(bool on);
  std::vector<Phase> phase_times() const;

  // Host wrapper (tests): field resized to 3 * nodes, whole field zeroed first.
  void spread_forces(const std::vector<Vec3>& X, const std::vector<Vec3>& F, std::vector<double>& field);

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace rbc::gpu
