// Tiled gather spreading (gpu/gpu_tiled_spreading.hpp). EXPERIMENTAL until run on a GPU.
#include <cub/device/device_radix_sort.cuh>

#include <algorithm>
#include <climits>
#include <stdexcept>

#include "core/ibm/marker_check.hpp"
#include "core/ibm/marker_stencil.hpp"
#include "core/ibm/tiled_gather.hpp"
#include "gpu/cuda_check.hpp"
#include "gpu/device_buffer.hpp"
#include "gpu/gpu_tiled_spreading.hpp"

namespace rbc::gpu {

namespace {

constexpr int T = ibm::kTileEdge;
constexpr int kTileNodes = T * T * T;  // 64: one thread per node of a tile
constexpr int kCap = GpuTiledSpreader::kMaxCandidates;
constexpr int kChunk = kTileNodes;     // candidate stencils staged per pass
constexpr int kMaxHomes = ibm::kMaxHomeTiles;

using ibm::TileStencil;
using Tiles = ibm::TileGrid;

__global__ void stencils(const Vec3* __restrict__ X, int M, Grid g, Tiles t, TileStencil* __restrict__ st,
                         unsigned* __restrict__ key, unsigned* __restrict__ val) {
  const int m = blockIdx.x * blockDim.x + threadIdx.x;
  if (m >= M) return;
  const TileStencil o = ibm::tile_stencil(ibm::marker_stencil(X[m]), g);
  st[m] = o;
  key[m] = static_cast<unsigned>(ibm::home_tile(o, g, t));
  val[m] = static_cast<unsigned>(m);
}

// Bin ranges of the sorted markers; every bin holding markers marks the tiles it can reach.
__global__ void bins(const unsigned* __restrict__ key, int M, Tiles t, int* __restrict__ begin, int* __restrict__ end,
                     unsigned char* __restrict__ active) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= M) return;
  const unsigned k = key[i];
  if (i + 1 == M || key[i + 1] != k) end[k] = i + 1;
  if (i > 0 && key[i - 1] == k) return;
  begin[k] = i;
  ibm::reachable_tiles(t, static_cast<int>(k), [active](int tile) { active[tile] = 1; });
}

__global__ void compact(unsigned char* __restrict__ active, int n, int* __restrict__ list, int* __restrict__ count) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n || !active[i]) return;
  active[i] = 0;  // ready for the next call
  list[atomicAdd(count, 1)] = i;
}

RBC_HD_INLINE bool tile_node(const Grid& g, const Tiles& t, int tile, int local, int& x, int& y, int& z) {
  const int tx = tile % t.ntx, ty = (tile / t.ntx) % t.nty, tz = tile / (t.ntx * t.nty);
  x = tx * T + local % T, y = ty * T + (local / T) % T, z = tz * T + local / (T * T);
  return x < g.nx && y < g.ny && z < g.nz;
}

__global__ void __launch_bounds__(kTileNodes) zero_tiles(const int* __restrict__ list, Grid g, Tiles t,
                                                         double* __restrict__ field) {
  int x, y, z;
  if (!tile_node(g, t, list[blockIdx.x], threadIdx.x, x, y, z)) return;
  const std::size_t N = g.nodes(), n = g.index(x, y, z);
  field[n] = 0.0, field[N + n] = 0.0, field[2 * N + n] = 0.0;
}

__global__ void __launch_bounds__(kTileNodes)
    tile_gather(const int* __restrict__ list, Grid g, Tiles t, const int* __restrict__ begin,
                const int* __restrict__ end, const unsigned* __restrict__ sorted_m, const TileStencil* __restrict__ st,
                const Vec3* __restrict__ F, double* __restrict__ field) {
  __shared__ int home_b[kMaxHomes], home_e[kMaxHomes];
  __shared__ int n_homes, n_cand;
  __shared__ unsigned cand[kCap];
  __shared__ TileStencil s_st[kChunk];
  __shared__ ibm::TileRowMasks s_rows[kChunk];
  __shared__ Vec3 s_F[kChunk];
  const int tile = list[blockIdx.x];
  const int tx = tile % t.ntx, ty = (tile / t.ntx) % t.nty, tz = tile / (t.ntx * t.nty);
  if (threadIdx.x == 0) {  // the home tiles that can reach this tile, their bins
    int homes[kMaxHomes];
    const int nh = ibm::candidate_homes(t, tx, ty, tz, homes);
    int h = 0, c = 0;
    for (int j = 0; j < nh; ++j) {
      const int k = homes[j];
      if (end[k] > begin[k]) home_b[h] = begin[k], home_e[h] = end[k], c += end[k] - begin[k], ++h;
    }
    n_homes = h;
    n_cand = c;
  }
  __syncthreads();
  int x, y, z;
  const bool inside = tile_node(g, t, tile, threadIdx.x, x, y, z);
  const int x0 = tx * T, y0 = ty * T, z0 = tz * T;  // the tile's first node
  const int lx = x - x0, ly = y - y0, lz = z - z0;
  double fx = 0.0, fy = 0.0, fz = 0.0;
  const int C = n_cand;
  if (C <= kCap) {
    // Candidates into shared memory, then a bitonic sort (ascending marker index).
    int P = 1;
    while (P < C) P <<= 1;
    for (int i = threadIdx.x; i < P; i += blockDim.x) {
      unsigned v = UINT_MAX;
      if (i < C) {
        int r = i, h = 0;
        while (r >= home_e[h] - home_b[h]) r -= home_e[h] - home_b[h], ++h;
        v = sorted_m[home_b[h] + r];
      }
      cand[i] = v;
    }
    __syncthreads();
    for (int k = 2; k <= P; k <<= 1)
      for (int j = k >> 1; j > 0; j >>= 1) {
        for (int i = threadIdx.x; i < P; i += blockDim.x) {
          const int l = i ^ j;
          if (l > i) {
            const bool up = (i & k) == 0;
            const unsigned a = cand[i], b = cand[l];
            if ((a > b) == up) cand[i] = b, cand[l] = a;
          }
        }
        __syncthreads();
      }
    for (int c0 = 0; c0 < C; c0 += kChunk) {
      const int len = min(kChunk, C - c0);
      if (static_cast<int>(threadIdx.x) < len) {
        const unsigned m = cand[c0 + threadIdx.x];
        const TileStencil sm = st[m];
        s_st[threadIdx.x] = sm;
        s_rows[threadIdx.x] = ibm::tile_row_masks(sm, g, x0, y0, z0);
        s_F[threadIdx.x] = F[m];
      }
      __syncthreads();
      if (inside)
        for (int j = 0; j < len; ++j) ibm::add_marker_at_local_node(s_st[j], s_rows[j], s_F[j], lx, ly, lz, fx, fy, fz);
      __syncthreads();
    }
  } else if (inside) {
    // Too many candidates for shared memory: merge the (ascending) bins per thread.
    int cur[kMaxHomes];
    for (int h = 0; h < n_homes; ++h) cur[h] = home_b[h];
    while (true) {
      int best = -1;
      unsigned bm = UINT_MAX;
      for (int h = 0; h < n_homes; ++h)
        if (cur[h] < home_e[h] && sorted_m[cur[h]] < bm) bm = sorted_m[cur[h]], best = h;
      if (best < 0) break;
      ++cur[best];
      const TileStencil sm = st[bm];
      ibm::add_marker_at_local_node(sm, ibm::tile_row_masks(sm, g, x0, y0, z0), F[bm], lx, ly, lz, fx, fy, fz);
    }
  }
  if (!inside) return;
  const std::size_t N = g.nodes(), n = g.index(x, y, z);
  field[n] = fx, field[N + n] = fy, field[2 * N + n] = fz;
}

unsigned blocks(long long n, int b) { return static_cast<unsigned>((n + b - 1) / b); }

}  // namespace

struct GpuTiledSpreader::Impl {
  Grid g;
  Tiles t;
  DeviceBuffer<TileStencil> st;
  DeviceBuffer<unsigned> key, key_sorted, val, val_sorted;
  DeviceBuffer<int> begin, end, list, prev_list, count;
  DeviceBuffer<unsigned char> active, temp;
  int prev = -1;  // active tiles of the previous call; -1: none yet (clear all)
  DeviceBuffer<Vec3> h_X, h_F;
  DeviceBuffer<double> h_field;
};

GpuTiledSpreader::GpuTiledSpreader(const Grid& g) : d_(std::make_unique<Impl>()) {
  Impl& s = *d_;
  s.g = g;
  s.t = ibm::tile_grid(g);
  const int n = s.t.count();
  for (DeviceBuffer<int>* b : {&s.begin, &s.end, &s.list, &s.prev_list}) b->resize(n);
  s.count.resize(1);
  s.active.resize(n);
  RBC_CUDA_CHECK(cudaMemset(s.active.data(), 0, n));
}
GpuTiledSpreader::~GpuTiledSpreader() = default;

void GpuTiledSpreader::spread(const Vec3* d_X, const Vec3* d_F, int M, double* d_field) {
  Impl& s = *d_;
  const Grid& g = s.g;
  const int nt = s.t.count();
  if (s.prev < 0) {
    RBC_CUDA_CHECK(cudaMemsetAsync(d_field, 0, 3 * g.nodes() * sizeof(double)));
  } else if (s.prev > 0) {
    zero_tiles<<<s.prev, kTileNodes>>>(s.prev_list.data(), g, s.t, d_field);
    RBC_CUDA_CHECK_LAUNCH();
  }
  s.prev = 0;
  if (M <= 0) return;
  if (static_cast<std::size_t>(M) > s.st.size()) {
    RBC_CUDA_CHECK(cudaDeviceSynchronize());
    s.st.resize(M);
    for (DeviceBuffer<unsigned>* b : {&s.key, &s.key_sorted, &s.val, &s.val_sorted}) b->resize(M);
  }
  stencils<<<blocks(M, 256), 256>>>(d_X, M, g, s.t, s.st.data(), s.key.data(), s.val.data());
  RBC_CUDA_CHECK_LAUNCH();
  int bits = 1;
  while (bits < 32 && ((static_cast<unsigned>(nt) - 1) >> bits) != 0) ++bits;
  std::size_t temp_bytes = 0;
  RBC_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(nullptr, temp_bytes, s.key.data(), s.key_sorted.data(), s.val.data(),
                                                 s.val_sorted.data(), M, 0, bits));
  if (s.temp.size() < temp_bytes) {
    RBC_CUDA_CHECK(cudaDeviceSynchronize());
    s.temp.resize(temp_bytes);
  }
  temp_bytes = s.temp.size();
  RBC_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(s.temp.data(), temp_bytes, s.key.data(), s.key_sorted.data(),
                                                 s.val.data(), s.val_sorted.data(), M, 0, bits));
  RBC_CUDA_CHECK(cudaMemsetAsync(s.begin.data(), 0, nt * sizeof(int)));
  RBC_CUDA_CHECK(cudaMemsetAsync(s.end.data(), 0, nt * sizeof(int)));
  RBC_CUDA_CHECK(cudaMemsetAsync(s.count.data(), 0, sizeof(int)));
  bins<<<blocks(M, 256), 256>>>(s.key_sorted.data(), M, s.t, s.begin.data(), s.end.data(), s.active.data());
  RBC_CUDA_CHECK_LAUNCH();
  compact<<<blocks(nt, 256), 256>>>(s.active.data(), nt, s.list.data(), s.count.data());
  RBC_CUDA_CHECK_LAUNCH();
  int active = 0;
  RBC_CUDA_CHECK(cudaMemcpy(&active, s.count.data(), sizeof(int), cudaMemcpyDeviceToHost));
  if (active > 0) {
    tile_gather<<<active, kTileNodes>>>(s.list.data(), g, s.t, s.begin.data(), s.end.data(), s.val_sorted.data(),
                                        s.st.data(), d_F, d_field);
    RBC_CUDA_CHECK_LAUNCH();
  }
  std::swap(s.list, s.prev_list);
  s.prev = active;
}

void GpuTiledSpreader::spread_forces(const std::vector<Vec3>& X, const std::vector<Vec3>& F,
                                     std::vector<double>& field) {
  if (F.size() != X.size()) throw std::invalid_argument("spread: F.size() != X.size()");
  ibm::check_markers_in_channel(d_->g, X);
  if (X.size() > static_cast<std::size_t>(INT_MAX)) throw std::length_error("spread: too many markers");
  d_->h_X.upload(X);
  d_->h_F.upload(F);
  d_->h_field.resize(3 * d_->g.nodes());
  d_->prev = -1;  // the staging field: clear all
  spread(d_->h_X.data(), d_->h_F.data(), static_cast<int>(X.size()), d_->h_field.data());
  d_->h_field.download(field);
  d_->prev = -1;  // the next device call writes another field
}

}  // namespace rbc::gpu
