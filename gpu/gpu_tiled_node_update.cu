// Node update by tiles (gpu/gpu_tiled_node_update.hpp; logic core/ibm/velocity_box.hpp).
#include <cub/block/block_scan.cuh>

#include <stdexcept>

#include "core/ibm/node_update.hpp"
#include "core/ibm/tiled_scatter.hpp"
#include "core/ibm/velocity_box.hpp"
#include "gpu/cuda_check.hpp"
#include "gpu/gpu_tiled_node_update.hpp"

namespace rbc::gpu {

namespace {

using namespace rbc::ibm;
constexpr int kMaxOwnSegments = (kTileEdge - kBinRowLow) * kTileEdge;  // lowest tile: 11 x 8 rows
constexpr std::size_t kBoxBytes = kBoxNodes * sizeof(Vec3);  // 52.7 kB: dynamic shared memory

// One block per tile: its own markers' segments laid end to end (block scan); if it has any,
// the box is loaded (consecutive threads, consecutive x), then each thread moves markers.
// 128 threads: 168 registers, 3 blocks per SM; 256 threads: capped at 128 registers (some
// spills), 2 blocks per SM. The 52.7 kB box allows 4 blocks. A benchmark picks (docs/gpu.md).
template <int kThreads>
__global__ void __launch_bounds__(kThreads, kThreads == 256 ? 2 : 3)
    tile_advance(Grid g, TileGrid t, const int* __restrict__ start, const int* __restrict__ sorted,
                 const Vec3* __restrict__ u, double wall_top, double wall_bottom, NodeIntegrator integrator,
                 double dt, Vec3* __restrict__ X) {
  static_assert(kMaxOwnSegments <= kThreads, "one own segment per thread");
  using Scan = cub::BlockScan<int, kThreads>;
  extern __shared__ Vec3 box[];
  __shared__ int seg_first[kMaxOwnSegments], seg_pos[kMaxOwnSegments];
  __shared__ typename Scan::TempStorage scan_tmp;
  const TileBox b = tile_box(t, g, static_cast<int>(blockIdx.x));
  const int ns = own_segments(b);
  int first = 0, len = 0, pos = 0, total = 0;
  if (static_cast<int>(threadIdx.x) < ns) {
    std::size_t fb, lb;
    own_segment(b, g, threadIdx.x, fb, lb);
    first = start[fb];
    len = start[lb + 1] - first;
  }
  Scan(scan_tmp).ExclusiveSum(len, pos, total);
  if (total == 0) return;  // the same in every thread
  if (static_cast<int>(threadIdx.x) < ns) seg_first[threadIdx.x] = first, seg_pos[threadIdx.x] = pos;
  for (int l = threadIdx.x; l < kBoxNodes; l += kThreads) {
    bool y_in;
    const std::size_t n = box_node(b, g, l, &y_in);
    if (y_in) box[l] = u[n];
  }
  __syncthreads();
  const BoxLatticeVelocity vel{box_velocity(box, u, g, b), wall_top, wall_bottom};
  for (int ci = threadIdx.x; ci < total; ci += kThreads) {
    const int k = segment_at(seg_pos, ns, ci);
    const int m = sorted[seg_first[k] + (ci - seg_pos[k])];
    X[m] = advance_position(X[m], dt, integrator, vel);
  }
}

}  // namespace

GpuTiledNodeUpdate::GpuTiledNodeUpdate(const Grid& g) : g_(g) {
  RBC_CUDA_CHECK(cudaFuncSetAttribute(tile_advance<128>, cudaFuncAttributeMaxDynamicSharedMemorySize,
                                      static_cast<int>(kBoxBytes)));
  RBC_CUDA_CHECK(cudaFuncSetAttribute(tile_advance<256>, cudaFuncAttributeMaxDynamicSharedMemorySize,
                                      static_cast<int>(kBoxBytes)));
}

void GpuTiledNodeUpdate::set_block_threads(int n) {
  if (n != 128 && n != 256) throw std::invalid_argument("GpuTiledNodeUpdate: threads per block must be 128 or 256");
  threads_ = n;
}
GpuTiledNodeUpdate::~GpuTiledNodeUpdate() = default;

void GpuTiledNodeUpdate::advance(const Vec3* d_u, WallSpeeds walls, NodeIntegrator integrator, double dt, Vec3* d_X,
                                 const GpuTiledSpreader::Bins& bins) {
  if (bins.M <= 0) return;
  const TileGrid t = tile_grid(g_);
  if (threads_ == 256)
    tile_advance<256><<<t.count(), 256, kBoxBytes>>>(g_, t, bins.start, bins.sorted, d_u, walls.top, walls.bottom,
                                                     integrator, dt, d_X);
  else
    tile_advance<128><<<t.count(), 128, kBoxBytes>>>(g_, t, bins.start, bins.sorted, d_u, walls.top, walls.bottom,
                                                     integrator, dt, d_X);
  RBC_CUDA_CHECK_LAUNCH();
}

}  // namespace rbc::gpu
