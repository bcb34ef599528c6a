// Tiled gather spreading (gpu/gpu_tiled_spreading.hpp; the logic is core/ibm/tiled_gather.hpp).
#include <cub/device/device_radix_sort.cuh>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <stdexcept>

#include "core/ibm/marker_check.hpp"
#include "core/ibm/marker_stencil.hpp"
#include "core/ibm/tiled_gather.hpp"
#include "gpu/cuda_check.hpp"
#include "gpu/device_buffer.hpp"
#include "gpu/gpu_tiled_spreading.hpp"
#include "gpu/stage_clock.cuh"

namespace rbc::gpu {

namespace {

constexpr int T = ibm::kTileEdge;
constexpr int kTileNodes = T * T * T;  // 64: one thread per node of a tile

using ibm::TileStencil;
using Tiles = ibm::TileGrid;

// Step 1: stencil and bin per marker; the tiles it touches are marked active.
__global__ void stencils(const Vec3* __restrict__ X, int M, Grid g, Tiles t, TileStencil* __restrict__ st,
                         unsigned* __restrict__ key, unsigned* __restrict__ val, unsigned char* __restrict__ active) {
  const int m = blockIdx.x * blockDim.x + threadIdx.x;
  if (m >= M) return;
  const TileStencil o = ibm::tile_stencil(ibm::marker_stencil(X[m]), g);
  st[m] = o;
  key[m] = static_cast<unsigned>(ibm::marker_bin(o, g));
  val[m] = static_cast<unsigned>(m);
  ibm::for_each_touched_tile(o, g, t, [active](int tile) { active[tile] = 1; });
}

// Bin ranges of the sorted markers (bins with no marker keep begin = end = 0).
__global__ void bin_ranges(const unsigned* __restrict__ key, int M, int* __restrict__ begin, int* __restrict__ end) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= M) return;
  const unsigned k = key[i];
  if (i + 1 == M || key[i + 1] != k) end[k] = i + 1;
  if (i == 0 || key[i - 1] != k) begin[k] = i;
}

RBC_HD_INLINE bool tile_node(const Grid& g, const Tiles& t, int tile, int local, int& x, int& y, int& z) {
  const int tx = tile % t.ntx, ty = (tile / t.ntx) % t.nty, tz = tile / (t.ntx * t.nty);
  x = tx * T + local % T, y = ty * T + (local / T) % T, z = tz * T + local / (T * T);
  return x < g.nx && y < g.ny && z < g.nz;
}

// Step 3: zero the tiles of the previous call that are not active now.
__global__ void __launch_bounds__(kTileNodes) zero_stale(const int* __restrict__ list, const int* __restrict__ count,
                                                         const unsigned char* __restrict__ active, Grid g, Tiles t,
                                                         double* __restrict__ field) {
  if (static_cast<int>(blockIdx.x) >= *count) return;
  const int tile = list[blockIdx.x];
  int x, y, z;
  if (active[tile] || !tile_node(g, t, tile, threadIdx.x, x, y, z)) return;
  const std::size_t N = g.nodes(), n = g.index(x, y, z);
  field[n] = 0.0, field[N + n] = 0.0, field[2 * N + n] = 0.0;
}

// The active tiles into a list (flags reset for the next call).
__global__ void compact(unsigned char* __restrict__ active, int n, int* __restrict__ list, int* __restrict__ count) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n || !active[i]) return;
  active[i] = 0;
  list[atomicAdd(count, 1)] = i;
}

// Step 4: one block per active tile (blocks beyond *count return), one thread per node.
__global__ void __launch_bounds__(kTileNodes)
    tile_gather(const int* __restrict__ list, const int* __restrict__ count, Grid g, Tiles t,
                const int* __restrict__ begin, const int* __restrict__ end, const unsigned* __restrict__ sorted_m,
                const TileStencil* __restrict__ st, const Vec3* __restrict__ F, double* __restrict__ field) {
  if (static_cast<int>(blockIdx.x) >= *count) return;
  int x, y, z;
  if (!tile_node(g, t, list[blockIdx.x], threadIdx.x, x, y, z)) return;
  const Vec3 f = ibm::gather_node_from_bins(g, begin, end, sorted_m, st, F, x, y, z);
  const std::size_t N = g.nodes(), n = g.index(x, y, z);
  field[n] = f.x, field[N + n] = f.y, field[2 * N + n] = f.z;
}

unsigned blocks(long long n, int b) { return static_cast<unsigned>((n + b - 1) / b); }

}  // namespace

struct GpuTiledSpreader::Impl {
  StageClock<5> clock;  // phases (set_phase_timing)
  Grid g;
  Tiles t;
  std::size_t nbins = 0;
  DeviceBuffer<TileStencil> st;
  DeviceBuffer<unsigned> key, key_sorted, val, val_sorted;
  DeviceBuffer<int> begin, end, list, prev_list, count, prev_count;
  DeviceBuffer<unsigned char> active, temp;
  bool clear_all = true;  // no previous call: zero the whole field
  DeviceBuffer<Vec3> h_X, h_F;
  DeviceBuffer<double> h_field;
};

GpuTiledSpreader::GpuTiledSpreader(const Grid& g) : d_(std::make_unique<Impl>()) {
  Impl& s = *d_;
  s.g = g;
  s.t = ibm::tile_grid(g);
  s.nbins = ibm::bin_count(g);
  if (s.nbins > static_cast<std::size_t>(INT_MAX)) throw std::length_error("tiled spreading: too many lattice nodes");
  const int n = s.t.count();
  for (DeviceBuffer<int>* b : {&s.list, &s.prev_list}) b->resize(n);
  s.begin.resize(s.nbins);
  s.end.resize(s.nbins);
  s.count.resize(1);
  s.prev_count.resize(1);
  RBC_CUDA_CHECK(cudaMemset(s.prev_count.data(), 0, sizeof(int)));
  s.active.resize(n);
  RBC_CUDA_CHECK(cudaMemset(s.active.data(), 0, n));
}
GpuTiledSpreader::~GpuTiledSpreader() = default;

void GpuTiledSpreader::spread(const Vec3* d_X, const Vec3* d_F, int M, double* d_field) {
  Impl& s = *d_;
  const Grid& g = s.g;
  const int nt = s.t.count();
  if (s.clear_all) {
    RBC_CUDA_CHECK(cudaMemsetAsync(d_field, 0, 3 * g.nodes() * sizeof(double)));
    RBC_CUDA_CHECK(cudaMemsetAsync(s.prev_count.data(), 0, sizeof(int)));
    s.clear_all = false;
  }
  // Slots 64 m + k are 32-bit (core/ibm/tiled_gather.hpp).
  if (M > static_cast<int>((UINT32_MAX / ibm::kStencilNodes))) throw std::length_error("tiled spreading: too many markers");
  if (M > 0 && static_cast<std::size_t>(M) > s.st.size()) {
    RBC_CUDA_CHECK(cudaDeviceSynchronize());
    s.st.resize(M);
    for (DeviceBuffer<unsigned>* b : {&s.key, &s.key_sorted, &s.val, &s.val_sorted}) b->resize(M);
  }
  s.clock.begin(0);
  if (M > 0) {
    stencils<<<blocks(M, 256), 256>>>(d_X, M, g, s.t, s.st.data(), s.key.data(), s.val.data(), s.active.data());
    RBC_CUDA_CHECK_LAUNCH();
    s.clock.next(0);
    int bits = 1;
    while (bits < 32 && ((s.nbins - 1) >> bits) != 0) ++bits;
    std::size_t temp_bytes = 0;
    RBC_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(nullptr, temp_bytes, s.key.data(), s.key_sorted.data(),
                                                   s.val.data(), s.val_sorted.data(), M, 0, bits));
    if (s.temp.size() < temp_bytes) {
      RBC_CUDA_CHECK(cudaDeviceSynchronize());
      s.temp.resize(temp_bytes);
    }
    temp_bytes = s.temp.size();
    RBC_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(s.temp.data(), temp_bytes, s.key.data(), s.key_sorted.data(),
                                                   s.val.data(), s.val_sorted.data(), M, 0, bits));
    s.clock.next(1);
    RBC_CUDA_CHECK(cudaMemsetAsync(s.begin.data(), 0, s.nbins * sizeof(int)));
    RBC_CUDA_CHECK(cudaMemsetAsync(s.end.data(), 0, s.nbins * sizeof(int)));
    bin_ranges<<<blocks(M, 256), 256>>>(s.key_sorted.data(), M, s.begin.data(), s.end.data());
    RBC_CUDA_CHECK_LAUNCH();
    s.clock.end(2);
  } else {
    s.clock.end(0);
  }
  s.clock.begin(3);
  zero_stale<<<nt, kTileNodes>>>(s.prev_list.data(), s.prev_count.data(), s.active.data(), g, s.t, d_field);
  RBC_CUDA_CHECK_LAUNCH();
  RBC_CUDA_CHECK(cudaMemsetAsync(s.count.data(), 0, sizeof(int)));
  compact<<<blocks(nt, 256), 256>>>(s.active.data(), nt, s.list.data(), s.count.data());
  RBC_CUDA_CHECK_LAUNCH();
  s.clock.next(3);
  tile_gather<<<nt, kTileNodes>>>(s.list.data(), s.count.data(), g, s.t, s.begin.data(), s.end.data(),
                                  s.val_sorted.data(), s.st.data(), d_F, d_field);
  RBC_CUDA_CHECK_LAUNCH();
  s.clock.end(4);
  std::swap(s.list, s.prev_list);
  std::swap(s.count, s.prev_count);
}

void GpuTiledSpreader::set_phase_timing(bool on) {
  d_->clock.clear();
  d_->clock.on = on;
}

std::vector<GpuTiledSpreader::Phase> GpuTiledSpreader::phase_times() const {
  static const char* const names[5] = {"stencils, bins, tiles marked", "radix sort of M bins",
                                       "bin ranges (memset + kernel)", "zero stale tiles + compact",
                                       "gather per node of active tiles"};
  std::vector<Phase> out;
  for (int k = 0; k < 5; ++k) out.push_back({names[k], d_->clock.total(k)});
  return out;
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
