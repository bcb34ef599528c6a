// Tiled spreading in fixed point (gpu/gpu_tiled_spreading.hpp; the logic is
// core/ibm/tiled_scatter.hpp, the arithmetic core/ibm/fixed_point_force.hpp).
#include <cub/block/block_scan.cuh>
#include <cub/device/device_scan.cuh>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/ibm/fixed_point_force.hpp"
#include "core/ibm/marker_bins.hpp"
#include "core/ibm/marker_check.hpp"
#include "core/ibm/marker_stencil.hpp"
#include "core/ibm/tiled_scatter.hpp"
#include "gpu/cuda_check.hpp"
#include "gpu/device_buffer.hpp"
#include "gpu/device_fixed_scale.hpp"
#include "gpu/fixed_scale_maxima.cuh"
#include "gpu/gpu_tiled_spreading.hpp"
#include "gpu/stage_clock.cuh"

namespace rbc::gpu {

namespace {

using namespace rbc::ibm;
// Threads per tile block: 256 for 8^3 tiles, 512 for 16^3 (two candidate segments each).
template <int E>
constexpr int tile_threads = E <= 8 ? 256 : 512;
// TileScatterMapping::candidates_capped: blocks per SM for 1,024 resident threads, 64 registers each.
template <int E>
constexpr int capped_blocks = 1024 / tile_threads<E>;
static_assert(max_segments<8> <= 2 * tile_threads<8> && max_segments<16> <= 2 * tile_threads<16>,
              "two candidate segments per thread");
// The tile kernels' shared memory is dynamic (16^3 tiles need more than the static 48 kB).
extern __shared__ __align__(16) unsigned char tile_smem[];

// Step 1: per marker its stencil, its bin and its rank in the bin (the count so far); the
// tiles its stencil touches are marked active. The fixed-point scale's maxima come with it:
// rank + 1 is a count its bin reached, and |F_m|_inf (gpu/fixed_scale_maxima.cuh).
template <int E>
__global__ void __launch_bounds__(256)
    stencils(const Vec3* __restrict__ X, const Vec3* __restrict__ F, int M, Grid g, WallSpreading rule,
             DeltaKernel kernel, TileGrid t,
             TileStencil* __restrict__ st, unsigned* __restrict__ bin, int* __restrict__ rank, int* __restrict__ count,
             unsigned char* __restrict__ active, unsigned long long* __restrict__ most) {
  const int m = blockIdx.x * blockDim.x + threadIdx.x;
  unsigned long long c = 0, a = 0;
  if (m < M) {
    const MarkerStencil ms = spreading_stencil(X[m], g.ny, rule, kernel);  // the wall rule's ghost sign
    const TileStencil o = tile_stencil(ms, g);
    st[m] = o;
    const unsigned b = static_cast<unsigned>(stencil_bin(ms, g));
    bin[m] = b;
    const int r = atomicAdd(count + b, 1);
    rank[m] = r;
    c = static_cast<unsigned long long>(r) + 1;
    a = static_cast<unsigned long long>(__double_as_longlong(max_abs_component(F[m])));
    for_each_touched_tile<E>(o, g, t, [active](int tile) { active[tile] = 1; });
  }
  reduce_scale_maxima(c, a, most);
}

// Step 3: markers into bin order (within a bin in arrival order: the sums are exact), and the
// counts back to zero for the next call.
__global__ void place(const unsigned* __restrict__ bin, const int* __restrict__ rank, int M,
                      const int* __restrict__ start, int* __restrict__ count, int* __restrict__ sorted) {
  const int m = blockIdx.x * blockDim.x + threadIdx.x;
  if (m >= M) return;
  const unsigned b = bin[m];
  sorted[start[b] + rank[m]] = m;
  count[b] = 0;
}

// Step 4: zero the tiles of the previous call that are not active now.
template <int E>
__global__ void __launch_bounds__(256) zero_stale(const int* __restrict__ list, const int* __restrict__ n,
                                                  const unsigned char* __restrict__ active, Grid g, TileGrid t,
                                                  double* __restrict__ field) {
  if (static_cast<int>(blockIdx.x) >= *n) return;
  const int tile = list[blockIdx.x];
  if (active[tile]) return;
  const TileBox b = tile_box<E>(t, g, tile);
  const std::size_t N = g.nodes();
  for (int l = threadIdx.x; l < tile_nodes<E>; l += blockDim.x) {
    int x, y, z;
    if (!tile_node<E>(b, l, x, y, z)) continue;
    const std::size_t n = g.index(x, y, z);
    field[n] = 0.0, field[N + n] = 0.0, field[2 * N + n] = 0.0;
  }
}

// The active tiles into a list (flags reset for the next call).
__global__ void compact(unsigned char* __restrict__ active, int n, int* __restrict__ list, int* __restrict__ count) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n || !active[i]) return;
  active[i] = 0;
  list[atomicAdd(count, 1)] = i;
}

// The tile's shared fixed-point accumulator, 3 x E^3 sums: 64-bit words, or each sum as two
// 32-bit words with the carry (core/ibm/fixed_point_force.hpp: on Hopper a 64-bit shared
// atomicAdd compiles to a compare-and-swap loop, a 32-bit one to one instruction).
template <SharedAccumulator A, int E>
struct TileAccumulator;

template <int E>
struct TileAccumulator<SharedAccumulator::u64, E> {
  unsigned long long w[3 * tile_nodes<E>];
  __device__ void clear(int i) { w[i] = 0; }
  __device__ void add(int i, std::uint64_t q) { atomicAdd(w + i, static_cast<unsigned long long>(q)); }
  __device__ std::uint64_t sum(int i) const { return w[i]; }
};

template <int E>
struct TileAccumulator<SharedAccumulator::split32, E> {
  unsigned lo[3 * tile_nodes<E>], hi[3 * tile_nodes<E>];
  __device__ void clear(int i) { lo[i] = 0, hi[i] = 0; }
  __device__ void add(int i, std::uint64_t q) {
    const SplitWords p = split_words(q);
    const unsigned h = p.hi + (p.lo ? carry_out(atomicAdd(lo + i, p.lo), p.lo) : 0u);
    if (h) atomicAdd(hi + i, h);
  }
  __device__ std::uint64_t sum(int i) const { return join_words(lo[i], hi[i]); }
};

// Four 32-bit sums of 16-bit digits (core/ibm/fixed_point_force.hpp): four atomics per sum whose
// values are never read, so nothing waits on them. Valid below kDigitTermsMax entries at a node
// (DigitGuard); the kernels otherwise run split32 in the same memory (it is smaller).
template <int E>
struct TileAccumulator<SharedAccumulator::digits16, E> {
  unsigned w[kDigitWords][3 * tile_nodes<E>];
  __device__ void clear(int i) {
    for (int k = 0; k < kDigitWords; ++k) w[k][i] = 0;
  }
  __device__ void add(int i, std::uint64_t q) {
    for (int k = 0; k < kDigitWords; ++k) atomicAdd(&w[k][i], digit16(q, k));
  }
  __device__ std::uint64_t sum(int i) const { return join_digits(w[0][i], w[1][i], w[2][i], w[3][i]); }
};

// The digits' precondition for one call: its fullest bin (DeviceFixedScale::last_most_per_bin)
// times entry_bound's per-bin factor, below kDigitTermsMax. The same value in every thread.
struct DigitGuard {
  const unsigned long long* most;
  long long per_bin;  // entry_bound(1, g)
  __device__ bool digits_hold() const {
    return static_cast<long long>(*most) < kDigitTermsMax / per_bin;  // most * per_bin < 2^16, no overflow
  }
};

// Step 5: one block per active tile (blocks beyond *n return). The candidate segments
// (core/ibm/tiled_scatter.hpp) are laid end to end by a block scan; each thread takes
// candidates, adds their entries in the tile to the shared fixed-point accumulator, and the
// block writes every node of the tile.
// A tile block's shared state: the accumulator and the candidate segments laid end to end
// (seg_first: each segment's first sorted position, seg_pos: its first candidate index).
template <SharedAccumulator A, int E>
struct TileShared {
  static constexpr int kThreads = tile_threads<E>;
  TileAccumulator<A, E> acc;
  int seg_first[max_segments<E>], seg_pos[max_segments<E>];
  typename cub::BlockScan<int, kThreads>::TempStorage scan;
};

struct TileWork {
  TileBox b;
  int ns, total;  // candidate segments, candidates
};

// The block's prologue: the accumulator cleared, the segments laid out. Ends with a barrier.
template <SharedAccumulator A, int E>
__device__ TileWork begin_tile(int tile, const Grid& g, const TileGrid& t, const int* __restrict__ start,
                               TileShared<A, E>& sh) {
  TileWork w;
  w.b = tile_box<E>(t, g, tile);
  const TileCandidates c = tile_candidates(w.b, g);
  w.ns = c.segments();
  for (int i = threadIdx.x; i < 3 * tile_nodes<E>; i += tile_threads<E>) sh.acc.clear(i);
  int first[2] = {0, 0}, len[2] = {0, 0}, pos[2];
  for (int j = 0; j < 2; ++j) {
    const int s = 2 * static_cast<int>(threadIdx.x) + j;
    if (s >= w.ns) continue;
    std::size_t fb, lb;
    candidate_segment(c, g, s, fb, lb);
    first[j] = start[fb];
    len[j] = start[lb + 1] - first[j];
  }
  cub::BlockScan<int, tile_threads<E>>(sh.scan).ExclusiveSum(len, pos, w.total);
  for (int j = 0; j < 2; ++j) {
    const int s = 2 * static_cast<int>(threadIdx.x) + j;
    if (s < w.ns) sh.seg_first[s] = first[j], sh.seg_pos[s] = pos[j];
  }
  __syncthreads();
  return w;
}

// Candidate ci < w.total: its marker.
template <class Shared>
__device__ int candidate_marker(const TileWork& w, const Shared& sh, const int* __restrict__ sorted, int ci) {
  const int k = segment_at(sh.seg_pos, w.ns, ci);
  return sorted[sh.seg_first[k] + (ci - sh.seg_pos[k])];
}

// The block's epilogue: every node of the tile from its accumulated words.
template <int E, class Acc>
__device__ void write_tile(const Acc& acc, const FixedScale& sc, const Grid& g, const TileBox& b,
                           double* __restrict__ field) {
  const std::size_t N = g.nodes();
  for (int l = threadIdx.x; l < tile_nodes<E>; l += tile_threads<E>) {
    int x, y, z;
    if (!tile_node<E>(b, l, x, y, z)) continue;
    const std::size_t nd = g.index(x, y, z);
    const int comp = sc.finite ? tile_nodes<E> : 0;  // non-finite: one count word per node (tile_node_force)
    field[nd] = tile_node_force(acc.sum(l), sc);
    field[N + nd] = tile_node_force(acc.sum(comp + l), sc);
    field[2 * N + nd] = tile_node_force(acc.sum(2 * comp + l), sc);
  }
}

#define RBC_TILE_SCATTER_PARAMS                                                                               \
  const int *__restrict__ list, const int *__restrict__ n, Grid g, TileGrid t, const int *__restrict__ start,  \
      const int *__restrict__ sorted, const TileStencil *__restrict__ st, const Vec3 *__restrict__ F,          \
      const FixedScale *__restrict__ scale, DigitGuard guard, double *__restrict__ field
#define RBC_TILE_SCATTER_ARGS list, n, g, t, start, sorted, st, F, scale, guard, field

template <SharedAccumulator A, bool kStrided, int E>
__device__ __forceinline__ void tile_scatter_body(RBC_TILE_SCATTER_PARAMS) {
  if constexpr (A == SharedAccumulator::digits16) {
    if (!guard.digits_hold()) return tile_scatter_body<SharedAccumulator::split32, kStrided, E>(RBC_TILE_SCATTER_ARGS);
  }
  auto& sh = *reinterpret_cast<TileShared<A, E>*>(tile_smem);
  if (static_cast<int>(blockIdx.x) >= *n) return;
  const TileWork w = begin_tile(list[blockIdx.x], g, t, start, sh);
  const TileBox& b = w.b;
  auto& acc = sh.acc;
  const FixedScale sc = *scale;
  for (int p = threadIdx.x; p < w.total; p += tile_threads<E>) {
    const int m = candidate_marker(w, sh, sorted, kStrided ? warp_strided(p, w.total) : p);
    const TileStencil s = st[m];
    const TileRowMasks r = tile_row_masks(s, g, b);
    if (!(r.x && r.y && r.z)) continue;
    const Vec3 Fm = F[m];
    if (!sc.finite) {  // some force is inf or NaN: count the entries (tile_node_force)
      for_each_entry_in_tile<E>(s, r, [&](int l, double) { acc.add(l, 1u); });
      continue;
    }
    for_each_entry_in_tile<E>(s, r, [&](int l, double D) {
      const FixedForce q = quantized_contribution(D, Fm, sc);
      acc.add(l, q.x);
      acc.add(tile_nodes<E> + l, q.y);
      acc.add(2 * tile_nodes<E> + l, q.z);
    });
  }
  __syncthreads();
  write_tile<E>(acc, sc, g, b, field);
}

template <SharedAccumulator A, bool kStrided, int E>
__global__ void __launch_bounds__(tile_threads<E>) tile_scatter(RBC_TILE_SCATTER_PARAMS) {
  tile_scatter_body<A, kStrided, E>(RBC_TILE_SCATTER_ARGS);
}

// TileScatterMapping::candidates_capped: the same with registers for capped_blocks<E> blocks per SM.
template <SharedAccumulator A, int E>
__global__ void __launch_bounds__(tile_threads<E>, capped_blocks<E>) tile_scatter_capped(RBC_TILE_SCATTER_PARAMS) {
  tile_scatter_body<A, false, E>(RBC_TILE_SCATTER_ARGS);
}

// The per-entry mapping (TileScatterMapping::entries): each warp takes 32 candidates at a time,
// packs their entries in the tile (core/ibm/tiled_scatter.hpp: pack_entries) into shared
// memory, and its 32 lanes add consecutive entries of that dense range; entry e belongs to the
// last candidate whose first entry is <= e (segment_at). Prologue and epilogue as tile_scatter.
constexpr int kBatch = 32;  // candidates per warp and round: one per lane
static_assert(kBatch == 32, "the warp scan and the packing take one candidate per lane");

struct EntryRecord {
  PackedEntries p;
  Vec3 F;
};

template <SharedAccumulator A, int E>
struct EntryShared : TileShared<A, E> {
  static constexpr int kWarps = tile_threads<E> / 32;
  EntryRecord rec[kWarps][kBatch];
  int first_entry[kWarps][kBatch];
};

template <SharedAccumulator A, int E>
__device__ __forceinline__ void tile_scatter_entries_body(RBC_TILE_SCATTER_PARAMS) {
  if constexpr (A == SharedAccumulator::digits16) {
    if (!guard.digits_hold()) return tile_scatter_entries_body<SharedAccumulator::split32, E>(RBC_TILE_SCATTER_ARGS);
  }
  using Shared = EntryShared<A, E>;
  auto& sh = *reinterpret_cast<Shared*>(tile_smem);
  if (static_cast<int>(blockIdx.x) >= *n) return;
  const TileWork w = begin_tile<A, E>(list[blockIdx.x], g, t, start, sh);
  const TileBox& b = w.b;
  auto& acc = sh.acc;
  const FixedScale sc = *scale;
  const int lane = threadIdx.x % 32, warp = threadIdx.x / 32;
  EntryRecord* R = sh.rec[warp];
  int* e0 = sh.first_entry[warp];
  for (int base = warp * kBatch; base < w.total; base += Shared::kWarps * kBatch) {
    // Each lane packs one candidate; a warp scan gives each its first entry.
    int cnt = 0;
    const int ci = base + lane;
    if (ci < w.total) {
      const int m = candidate_marker(w, sh, sorted, ci);
      const TileStencil s = st[m];
      pack_entries<E>(s, tile_row_masks(s, g, b), R[lane].p);
      R[lane].F = F[m];
      cnt = R[lane].p.count();
    }
    int incl = cnt;
    for (int o = 1; o < 32; o *= 2) {
      const int v = __shfl_up_sync(0xffffffffu, incl, o);
      if (lane >= o) incl += v;
    }
    const int entries = __shfl_sync(0xffffffffu, incl, 31);
    e0[lane] = incl - cnt;
    __syncwarp();
    for (int e = lane; e < entries; e += 32) {
      const int j = segment_at(e0, kBatch, e);
      int l;
      double D;
      packed_entry(R[j].p, e - e0[j], l, D);
      if (!sc.finite) {  // some force is inf or NaN: count the entries (tile_node_force)
        acc.add(l, 1u);
        continue;
      }
      const FixedForce q = quantized_contribution(D, R[j].F, sc);
      acc.add(l, q.x);
      acc.add(tile_nodes<E> + l, q.y);
      acc.add(2 * tile_nodes<E> + l, q.z);
    }
    __syncwarp();
  }
  __syncthreads();
  write_tile<E>(acc, sc, g, b, field);
}

template <SharedAccumulator A, int E>
__global__ void __launch_bounds__(tile_threads<E>) tile_scatter_entries(RBC_TILE_SCATTER_PARAMS) {
  tile_scatter_entries_body<A, E>(RBC_TILE_SCATTER_ARGS);
}
#undef RBC_TILE_SCATTER_ARGS
#undef RBC_TILE_SCATTER_PARAMS

unsigned blocks(long long n, int b) { return static_cast<unsigned>((n + b - 1) / b); }

// The scatter kernel for the switches, with its dynamic shared memory allowed.
struct ScatterLaunch {
  void (*kernel)(const int*, const int*, Grid, TileGrid, const int*, const int*, const TileStencil*, const Vec3*,
                 const FixedScale*, DigitGuard, double*);
  std::size_t smem;
};

template <SharedAccumulator A, int E>
ScatterLaunch scatter_kernel_of(TileScatterMapping mapping) {
  if (mapping == TileScatterMapping::entries) return {tile_scatter_entries<A, E>, sizeof(EntryShared<A, E>)};
  const std::size_t smem = sizeof(TileShared<A, E>);
  if (mapping == TileScatterMapping::strided_candidates) return {tile_scatter<A, true, E>, smem};
  if (mapping == TileScatterMapping::candidates_capped) return {tile_scatter_capped<A, E>, smem};
  return {tile_scatter<A, false, E>, smem};
}

template <int E>
ScatterLaunch scatter_kernel(SharedAccumulator acc, TileScatterMapping mapping) {
  using SA = SharedAccumulator;
  const ScatterLaunch l = acc == SA::u64        ? scatter_kernel_of<SA::u64, E>(mapping)
                          : acc == SA::digits16 ? scatter_kernel_of<SA::digits16, E>(mapping)
                                                : scatter_kernel_of<SA::split32, E>(mapping);
  static bool allowed[3][4] = {};  // per accumulator and mapping, once per process and edge
  bool& done = allowed[static_cast<int>(acc)][static_cast<int>(mapping)];
  if (!done) {
    int device = 0, most = 0;
    RBC_CUDA_CHECK(cudaGetDevice(&device));
    RBC_CUDA_CHECK(cudaDeviceGetAttribute(&most, cudaDevAttrMaxSharedMemoryPerBlockOptin, device));
    if (l.smem > static_cast<std::size_t>(most))
      throw std::invalid_argument("tiled spreading: this accumulator, mapping and tile edge need " +
                                  std::to_string(l.smem) + " B of shared memory per block, the device allows " +
                                  std::to_string(most));
    RBC_CUDA_CHECK(cudaFuncSetAttribute(l.kernel, cudaFuncAttributeMaxDynamicSharedMemorySize, static_cast<int>(l.smem)));
  }
  done = true;
  return l;
}

}  // namespace

struct GpuTiledSpreader::Impl {
  explicit Impl(const Grid& grid) : g(grid), t(tile_grid(grid)), nbins(bin_count(grid)), scale(grid) {}
  template <int E>
  void spread(const Vec3* d_X, const Vec3* d_F, int M, double* d_field);
  Grid g;
  TileGrid t;  // of the current edge
  int edge = kTileEdge;
  std::size_t nbins;
  DeviceFixedScale scale;
  StageClock<4> clock;  // phases (set_phase_timing)
  DeviceBuffer<TileStencil> st;
  DeviceBuffer<unsigned> bin;
  DeviceBuffer<int> rank, sorted, count, start, list, prev_list, n, prev_n;
  DeviceBuffer<unsigned char> active, temp;
  bool clear_all = true;  // no previous call: zero the whole field
  SharedAccumulator accumulator = SharedAccumulator::split32;
  WallSpreading rule = WallSpreading::adjoint;
  DeltaKernel kernel = DeltaKernel::cosine4;
  TileScatterMapping mapping = TileScatterMapping::candidates;  // set_scatter_mapping
  DeviceBuffer<Vec3> h_X, h_F;
  DeviceBuffer<double> h_field;
};

GpuTiledSpreader::GpuTiledSpreader(const Grid& g) {
  if (bin_count(g) >= static_cast<std::size_t>(INT_MAX)) throw std::length_error("tiled spreading: too many lattice nodes");
  d_ = std::make_unique<Impl>(g);
  Impl& s = *d_;
  const int nt = s.t.count();  // the most tiles (8^3)
  for (DeviceBuffer<int>* b : {&s.list, &s.prev_list}) b->resize(nt);
  s.count.resize(s.nbins + 1);  // count[nbins] stays 0: start[nbins] = M
  RBC_CUDA_CHECK(cudaMemset(s.count.data(), 0, (s.nbins + 1) * sizeof(int)));
  s.start.resize(s.nbins + 1);
  s.n.resize(1);
  s.prev_n.resize(1);
  RBC_CUDA_CHECK(cudaMemset(s.prev_n.data(), 0, sizeof(int)));
  s.active.resize(nt);
  RBC_CUDA_CHECK(cudaMemset(s.active.data(), 0, nt));
  std::size_t temp_bytes = 0;
  RBC_CUDA_CHECK(cub::DeviceScan::ExclusiveSum(nullptr, temp_bytes, s.count.data(), s.start.data(),
                                               static_cast<int>(s.nbins + 1)));
  s.temp.resize(std::max<std::size_t>(temp_bytes, 1));
}
GpuTiledSpreader::~GpuTiledSpreader() = default;

void GpuTiledSpreader::spread(const Vec3* d_X, const Vec3* d_F, int M, double* d_field) {
  if (d_->edge == 16)
    d_->spread<16>(d_X, d_F, M, d_field);
  else
    d_->spread<kTileEdge>(d_X, d_F, M, d_field);
}

template <int E>
void GpuTiledSpreader::Impl::spread(const Vec3* d_X, const Vec3* d_F, int M, double* d_field) {
  Impl& s = *this;
  const int nt = s.t.count();
  if (s.clear_all) {
    RBC_CUDA_CHECK(cudaMemsetAsync(d_field, 0, 3 * g.nodes() * sizeof(double)));
    RBC_CUDA_CHECK(cudaMemsetAsync(s.prev_n.data(), 0, sizeof(int)));
    s.clear_all = false;
  }
  if (M < 0) M = 0;
  if (M > 0 && static_cast<std::size_t>(M) > s.st.size()) {
    RBC_CUDA_CHECK(cudaDeviceSynchronize());
    s.st.resize(M);
    s.bin.resize(M);
    for (DeviceBuffer<int>* b : {&s.rank, &s.sorted}) b->resize(M);
  }
  s.clock.begin(0);
  if (M > 0) {
    stencils<E><<<blocks(M, 256), 256>>>(d_X, d_F, M, g, s.rule, s.kernel, s.t, s.st.data(), s.bin.data(), s.rank.data(),
                                       s.count.data(), s.active.data(), s.scale.maxima());
    RBC_CUDA_CHECK_LAUNCH();
  }
  s.scale.finish();
  s.clock.next(0);
  std::size_t temp_bytes = s.temp.size();
  RBC_CUDA_CHECK(cub::DeviceScan::ExclusiveSum(s.temp.data(), temp_bytes, s.count.data(), s.start.data(),
                                               static_cast<int>(s.nbins + 1)));
  if (M > 0) {
    place<<<blocks(M, 256), 256>>>(s.bin.data(), s.rank.data(), M, s.start.data(), s.count.data(), s.sorted.data());
    RBC_CUDA_CHECK_LAUNCH();
  }
  s.clock.next(1);
  zero_stale<E><<<nt, 256>>>(s.prev_list.data(), s.prev_n.data(), s.active.data(), g, s.t, d_field);
  RBC_CUDA_CHECK_LAUNCH();
  RBC_CUDA_CHECK(cudaMemsetAsync(s.n.data(), 0, sizeof(int)));
  compact<<<blocks(nt, 256), 256>>>(s.active.data(), nt, s.list.data(), s.n.data());
  RBC_CUDA_CHECK_LAUNCH();
  s.clock.next(2);
  const ScatterLaunch l = scatter_kernel<E>(s.accumulator, s.mapping);
  const DigitGuard guard{s.scale.last_most_per_bin(), entry_bound(1, g)};
  l.kernel<<<nt, tile_threads<E>, l.smem>>>(s.list.data(), s.n.data(), g, s.t, s.start.data(), s.sorted.data(),
                                           s.st.data(), d_F, s.scale.device(), guard, d_field);
  RBC_CUDA_CHECK_LAUNCH();
  s.clock.end(3);
  std::swap(s.list, s.prev_list);
  std::swap(s.n, s.prev_n);
}

void GpuTiledSpreader::set_phase_timing(bool on) {
  d_->clock.clear();
  d_->clock.on = on;
}

std::vector<GpuTiledSpreader::Phase> GpuTiledSpreader::phase_times() const {
  static const char* const names[4] = {"stencils, bins, tiles marked, scale", "scan of bin counts + placement",
                                       "zero stale tiles + compact", "scatter per active tile"};
  std::vector<Phase> out;
  for (int k = 0; k < 4; ++k) out.push_back({names[k], d_->clock.total(k)});
  return out;
}

void GpuTiledSpreader::set_shared_accumulator(SharedAccumulator a) { d_->accumulator = a; }
void GpuTiledSpreader::set_wall_spreading(WallSpreading rule) { d_->rule = rule; }
void GpuTiledSpreader::set_delta_kernel(DeltaKernel kernel) {
  d_->kernel = kernel;
  d_->scale.set_delta_kernel(kernel);
}
void GpuTiledSpreader::set_scatter_mapping(TileScatterMapping m) { d_->mapping = m; }

void GpuTiledSpreader::check_tile_edge(int edge) {
  if (edge != 8 && edge != 16) throw std::invalid_argument("tiled spreading: tile edge must be 8 or 16");
}

void GpuTiledSpreader::set_tile_edge(int edge) {
  check_tile_edge(edge);
  if (edge == d_->edge) return;
  d_->edge = edge;
  d_->t = edge == 16 ? tile_grid<16>(d_->g) : tile_grid<8>(d_->g);
  d_->clear_all = true;  // the previous call's tiles are of the other edge: zero the whole field
}

ibm::FixedScale GpuTiledSpreader::last_scale() const { return d_->scale.download(); }

long long GpuTiledSpreader::last_most_per_bin() const {
  unsigned long long most = 0;
  RBC_CUDA_CHECK(cudaMemcpy(&most, d_->scale.last_most_per_bin(), sizeof most, cudaMemcpyDeviceToHost));
  return static_cast<long long>(most);
}

void GpuTiledSpreader::spread_forces(const std::vector<Vec3>& X, const std::vector<Vec3>& F,
                                     std::vector<double>& field) {
  if (F.size() != X.size()) throw std::invalid_argument("spread: F.size() != X.size()");
  ibm::check_markers_in_channel(d_->g, X);
  if (X.size() > static_cast<std::size_t>(INT_MAX)) throw std::length_error("spread: too many markers");
  d_->h_X.upload(X);
  d_->h_F.upload(F);
  d_->h_field.resize(3 * d_->g.nodes());
  d_->clear_all = true;  // the staging field
  spread(d_->h_X.data(), d_->h_F.data(), static_cast<int>(X.size()), d_->h_field.data());
  d_->h_field.download(field);
  d_->clear_all = true;  // the next device call writes another field
}

}  // namespace rbc::gpu
