#pragma once
// CUDA kernels of the immersed-boundary stages (gpu/gpu_ibm.cu drives them). They call the
// same core/ibm/ functions as reference/ibm_interpolation.cpp, ibm_spreading.cpp and
// ibm_node_update.cpp; only the loops differ. Every sum that the reference evaluates in a fixed
// order is evaluated in that order by one thread here, so the verification build (--fmad=false)
// reproduces it bit for bit. The one exception is spread_atomic_op (documented fast path).
#include <cuda_runtime.h>

#include <climits>
#include <cstddef>
#include <cstdint>

#include "core/ibm/gather_node_force.hpp"
#include "core/ibm/interpolate_velocity.hpp"
#include "core/ibm/marker_stencil.hpp"
#include "core/ibm/node_update.hpp"
#include "core/lbm/grid.hpp"
#include "core/vec3.hpp"

namespace rbc::gpu::ibm_kernels {

constexpr int kMarkerBlock = 128;  // one thread per marker
constexpr int kSlotMarkers = 4;    // per-slot kernels: 4 markers x 64 stencil entries per block
constexpr int kSlotBlock = kSlotMarkers * ibm::kStencilNodes;
constexpr int kRunBlock = 128;     // one thread per touched node (or per recorded node)

// ---- interpolation and node update: one thread per marker -----------------------------------

// v(X_m) = sum_k D u over the 64 stencil entries in order k (eq. delta_f, ghost rule):
// the reference's loop body, reference/ibm_interpolation.cpp.
__global__ void __launch_bounds__(kMarkerBlock)
interpolate(const double* __restrict__ u, Grid g, double wall_top, double wall_bottom,
                    const Vec3* __restrict__ X, int M, Vec3* __restrict__ v) {
  const int m = blockIdx.x * blockDim.x + threadIdx.x;
  if (m >= M) return;
  v[m] = ibm::interpolate_velocity(u, g, wall_top, wall_bottom, X[m]);
}

// X_m <- Euler / RK4 step on the frozen field (k1..k4 in the order of advance_position):
// reference/ibm_node_update.cpp. In place: each thread reads and writes only its marker.
__global__ void __launch_bounds__(kMarkerBlock)
advance(ibm::LatticeVelocity vel, ibm::NodeIntegrator integrator, double dt, Vec3* __restrict__ X,
                int M) {
  const int m = blockIdx.x * blockDim.x + threadIdx.x;
  if (m >= M) return;
  X[m] = ibm::advance_position(X[m], dt, integrator, vel);
}

// ---- node update with the block's velocities in shared memory ---------------------------------

// The same advance_position, but the fluid velocities of the box spanned by the block's stencils
// (at the markers' start positions) are first copied to shared memory, coalesced; an entry
// outside the box (an RK4 stage that crossed a row, a box too large) reads global memory. The
// values are the same doubles either way, so the result is bitwise that of `advance`. The
// markers are consecutive, Morton-ordered within a cell (decision 34): their stencils overlap.
constexpr int kBoxMarkers = 64;
constexpr int kBoxNodes = 2000;  // 3 x 8 B x 2000 = 48,000 B of static shared memory

struct BoxVelocity {
  const double* s;  // s[a * V + b], b = i + bx (j + by k)
  int x0, y0, z0, bx, by, bz;
  ibm::FieldVelocity field;
  __device__ Vec3 operator()(int x, int y, int z) const {
    const unsigned i = x - x0, j = y - y0, k = z - z0;
    if (i < static_cast<unsigned>(bx) && j < static_cast<unsigned>(by) && k < static_cast<unsigned>(bz)) {
      const int V = bx * by * bz, b = static_cast<int>(i) + bx * (static_cast<int>(j) + by * static_cast<int>(k));
      return {s[b], s[V + b], s[2 * V + b]};
    }
    return field(x, y, z);
  }
};

__global__ void __launch_bounds__(kBoxMarkers)
advance_boxed(const double* __restrict__ u, Grid g, double wall_top, double wall_bottom,
              ibm::NodeIntegrator integrator, double dt, Vec3* __restrict__ X, int M) {
  __shared__ double su[3 * kBoxNodes];
  __shared__ int lo[3], hi[3];
  if (threadIdx.x < 3) lo[threadIdx.x] = INT_MAX, hi[threadIdx.x] = INT_MIN;
  __syncthreads();
  const int m = blockIdx.x * kBoxMarkers + threadIdx.x;
  Vec3 Xm{0, 0, 0};
  if (m < M) {
    Xm = X[m];
    const ibm::StencilRows r = ibm::stencil_rows(ibm::marker_stencil(Xm), g);
    int a[3] = {r.x[0], r.y[0], r.z[0]}, b[3] = {r.x[0], r.y[0], r.z[0]};
    for (int j = 1; j < 4; ++j) {
      a[0] = min(a[0], r.x[j]), b[0] = max(b[0], r.x[j]);
      a[1] = min(a[1], r.y[j]), b[1] = max(b[1], r.y[j]);
      a[2] = min(a[2], r.z[j]), b[2] = max(b[2], r.z[j]);
    }
    for (int d = 0; d < 3; ++d) atomicMin(&lo[d], a[d]), atomicMax(&hi[d], b[d]);
  }
  __syncthreads();
  int bx = hi[0] - lo[0] + 1, by = hi[1] - lo[1] + 1, bz = hi[2] - lo[2] + 1;
  if (bx <= 0 || static_cast<long long>(bx) * by * bz > kBoxNodes) bx = by = bz = 0;  // global reads only
  const int V = bx * by * bz;
  const std::size_t N = g.nodes();
  for (int i = threadIdx.x; i < V; i += kBoxMarkers) {
    const int ix = i % bx, t = i / bx, iy = t % by, iz = t / by;
    const std::size_t n = g.index(lo[0] + ix, lo[1] + iy, lo[2] + iz);
    su[i] = u[n], su[V + i] = u[N + n], su[2 * V + i] = u[2 * N + n];
  }
  __syncthreads();
  if (m >= M) return;
  const ibm::InterpolatedVelocity<BoxVelocity> vel{
      BoxVelocity{su, lo[0], lo[1], lo[2], bx, by, bz, ibm::FieldVelocity{u, g}}, g, wall_top, wall_bottom};
  X[m] = ibm::advance_position(Xm, dt, integrator, vel);
}

// ---- per-slot kernels: thread (m, k) handles stencil entry k of marker m --------------------

// The block's kSlotMarkers stencils are built once (marker_stencil, 4 threads) into shared
// memory; then each of the 64 threads of a marker takes its entry k (stencil_node, with the
// wall mirror rule) and hands (m, slot = 64 m + k, entry) to op. Consecutive threads write
// consecutive slots (coalesced).
template <class Op>
__global__ void __launch_bounds__(kSlotBlock) for_each_slot(const Vec3* __restrict__ X, int M, Grid g, Op op) {
  static_assert(sizeof(ibm::MarkerStencil) % sizeof(double) == 0 && alignof(ibm::MarkerStencil) <= alignof(double),
                "MarkerStencil must fit shared storage of doubles");
  __shared__ double raw[kSlotMarkers * sizeof(ibm::MarkerStencil) / sizeof(double)];
  ibm::MarkerStencil* st = reinterpret_cast<ibm::MarkerStencil*>(raw);
  const int first = blockIdx.x * kSlotMarkers;
  if (threadIdx.x < kSlotMarkers && first + static_cast<int>(threadIdx.x) < M)
    st[threadIdx.x] = ibm::marker_stencil(X[first + threadIdx.x]);
  __syncthreads();
  const int local = threadIdx.x / ibm::kStencilNodes, k = threadIdx.x % ibm::kStencilNodes;
  const int m = first + local;
  if (m >= M) return;
  const std::uint32_t slot = static_cast<std::uint32_t>(ibm::kStencilNodes) * static_cast<std::uint32_t>(m) + k;
  op(m, slot, ibm::stencil_node(st[local], g, k));
}

// Step 1 of the gather (reference ForceSpreader::spread, "1. Contributions"): key = node,
// value = slot (ascending with the array position, which the stable sort keeps within a node),
// and the weight D per slot.
struct WriteContribution {
  std::uint32_t* key;
  std::uint32_t* slot;
  double* D;
  __device__ void operator()(int, std::uint32_t s, const ibm::StencilNode& e) const {
    key[s] = static_cast<std::uint32_t>(e.node);
    slot[s] = s;
    D[s] = e.D;
  }
};

// Fast path: f(x_n) += D F_m with atomicAdd. The products are the gather's, but the order of
// the additions at a node is the hardware's: not bitwise reproducible.
struct AtomicSpread {
  const Vec3* F;
  double* field;
  std::size_t N;
  __device__ void operator()(int m, std::uint32_t, const ibm::StencilNode& e) const {
    const Vec3 Fm = F[m];
    atomicAdd(field + e.node, e.D * Fm.x);
    atomicAdd(field + N + e.node, e.D * Fm.y);
    atomicAdd(field + 2 * N + e.node, e.D * Fm.z);
  }
};

// Clear after an atomic spread: zero every node of the recorded markers' stencils (a node hit
// by several entries is zeroed several times; same value).
struct ZeroStencilNode {
  double* field;
  std::size_t N;
  __device__ void operator()(int, std::uint32_t, const ibm::StencilNode& e) const {
    field[e.node] = 0.0;
    field[N + e.node] = 0.0;
    field[2 * N + e.node] = 0.0;
  }
};

// ---- gather over the sorted contributions ------------------------------------------------

// Step 3 of the gather: touched node r (= node[r]) owns the sorted contributions
// [start[r], start[r + 1]) (the last run ends at n); it sums D F_m over them in that order
// (ascending slot 64 m + k), from 0.0, fx, fy, fz separately, exactly the reference's loop.
// *T (number of touched nodes) is read on the device: the launch covers an upper bound.
__global__ void __launch_bounds__(kRunBlock)
gather_runs(const std::uint32_t* __restrict__ node, const std::uint32_t* __restrict__ start,
            const int* __restrict__ T, int n, const std::uint32_t* __restrict__ sorted_slot,
            const double* __restrict__ D, const Vec3* __restrict__ F, std::size_t N, double* __restrict__ field) {
  const int r = blockIdx.x * blockDim.x + threadIdx.x;
  const int runs = *T;
  if (r >= runs) return;
  const int end = r + 1 < runs ? static_cast<int>(start[r + 1]) : n;
  const Vec3 f = ibm::gather_node_force(sorted_slot, start[r], static_cast<std::size_t>(end), D, F);
  const std::size_t nd = node[r];
  field[nd] = f.x;
  field[N + nd] = f.y;
  field[2 * N + nd] = f.z;
}

// Clear after a gather spread (ForceSpreader::Clear::touched): zero the *T recorded nodes.
__global__ void __launch_bounds__(kRunBlock)
zero_nodes(const std::uint32_t* __restrict__ node, const int* __restrict__ T, std::size_t N,
           double* __restrict__ field) {
  const int r = blockIdx.x * blockDim.x + threadIdx.x;
  if (r >= *T) return;
  const std::size_t nd = node[r];
  field[nd] = 0.0;
  field[N + nd] = 0.0;
  field[2 * N + nd] = 0.0;
}

}  // namespace rbc::gpu::ibm_kernels
