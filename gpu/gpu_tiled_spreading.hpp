#pragma once
// Tiled spreading (host header: no CUDA types): the field of reference::ForceSpreader bit for
// bit, f(x_n) = sum_m F_m D(x_n - X_m) in fixed point (core/ibm/fixed_point_force.hpp), without
// sorting the 64 M contributions and without global atomics on the field (the logic,
// host and device, is core/ibm/tiled_scatter.hpp):
//   1. per marker: its stencil and bin (its first node), its rank in the bin (an atomic count);
//      the 8^3 tiles its stencil touches are marked active; the maxima of the fixed-point
//      scale (the most markers in one bin, max |F|) come with it;
//   2. an exclusive scan of the bin counts, and the markers placed in bin order;
//   3. nodes of tiles active at the previous call but not now are zeroed;
//   4. one block per active tile: its candidates (a few runs of binned markers) add their
//      entries in the tile to a shared-memory integer accumulator; the block then writes every
//      node of the tile.
// Work: O(M) plus a scan over the bins (one per lattice node) per call; traffic about 720 B
// per marker (each candidate's stencil is read by about 2.6 tiles) plus 8 B per bin and 24 B per
// active node (bench_gpu_coupled's model). 4.58 ms at phi = 0.41 on an H100 (docs/gpu-performance.md).
#include <memory>
#include <vector>

#include "core/ibm/fixed_point_force.hpp"
#include "core/ibm/marker_stencil.hpp"
#include "core/lbm/grid.hpp"
#include "core/vec3.hpp"

namespace rbc::gpu {

// The tile's shared accumulator: 64-bit words, or two 32-bit words per sum (the default; the
// same bits, decision 39), or four 32-bit sums of 16-bit digits added by atomics whose value is
// never read back (no carry to wait for; core/ibm/fixed_point_force.hpp). The digits need fewer
// than 2^16 entries at a node (core/ibm/marker_bins.hpp, entry_bound of the call's fullest bin);
// a call above that adds as split32 in the same words. A benchmark switch; the same bits.
enum class SharedAccumulator { u64, split32, digits16 };

// A tile's work over its threads (core/ibm/tiled_scatter.hpp):
//  - candidates: a thread per candidate, consecutive candidates on neighbouring lanes, each
//    walking its rows in the tile (the default);
//  - strided_candidates: the same, the lanes' candidates warp_strided (total/32 apart);
//  - entries: each warp packs 32 candidates' entries (pack_entries) into one dense range and
//    its lanes take consecutive entries: every lane busy, no divergent row walks;
//  - candidates_capped: candidates with the registers capped for 4 blocks of 256 per SM (64 a
//    thread, against 75 and 3 blocks: Nsight Compute found the scatter register-limited;
//    docs/gpu-performance.md, "Latest"). The same arithmetic, so the same bits.
enum class TileScatterMapping { candidates, strided_candidates, entries, candidates_capped };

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

  // How spreading treats stencil rows beyond a wall (default adjoint; core/ibm/marker_stencil.hpp).
  void set_wall_spreading(ibm::WallSpreading rule);
  // The delta kernel's weights (default cosine4; core/ibm/delta_kernel.hpp).
  void set_delta_kernel(ibm::DeltaKernel kernel);
  void set_shared_accumulator(SharedAccumulator a);
  // How a tile's work is laid over its threads (a benchmark switch; the same bits).
  void set_scatter_mapping(TileScatterMapping m);
  // Tiles of 8^3 nodes (the default) or 16^3 (a benchmark switch: fewer candidates per marker,
  // 98 kB of shared accumulator per block; the same bits). Other values: std::invalid_argument.
  void set_tile_edge(int edge);
  static void check_tile_edge(int edge);  // the same std::invalid_argument, without a spreader

  // The fixed-point scale of the last call (synchronises; tests).
  ibm::FixedScale last_scale() const;
  // The most markers in one bin at the last call (synchronises; tests: with entry_bound, whether
  // SharedAccumulator::digits16 added in digits or fell back to split32).
  long long last_most_per_bin() const;

  // Host wrapper (tests): field resized to 3 * nodes, whole field zeroed first.
  void spread_forces(const std::vector<Vec3>& X, const std::vector<Vec3>& F, std::vector<double>& field);

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace rbc::gpu
