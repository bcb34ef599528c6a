#pragma once
// CUDA kernels of the immersed-boundary stages (gpu/gpu_ibm.cu drives them). They call the
// same core/ibm/ functions as reference/ibm_interpolation.cpp, ibm_spreading.cpp and
// ibm_node_update.cpp; only the loops differ. Every sum that the reference evaluates in a fixed
// order is evaluated in that order by one thread here, so the verification build (--fmad=false)
// reproduces it bit for bit. Spreading adds in fixed point (core/ibm/fixed_point_force.hpp), so
// its atomic path is bitwise too.
#include <cuda_runtime.h>

#include <cstddef>
#include <cstdint>

#include "core/ibm/fixed_point_force.hpp"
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
interpolate(const Vec3* __restrict__ u, Grid g, double wall_top, double wall_bottom, ibm::DeltaKernel kernel,
            const Vec3* __restrict__ X, int M, Vec3* __restrict__ v) {
  const int m = blockIdx.x * blockDim.x + threadIdx.x;
  if (m >= M) return;
  v[m] = ibm::interpolate_velocity(u, g, wall_top, wall_bottom, X[m], kernel);
}

// The packed velocity read as two aligned 16-byte loads per node instead of three 8-byte ones:
// the same doubles, so the same sums. Node n's 24 bytes start at byte 24 n, 16-aligned for even
// n: even n reads (ux, uy | uz, .), odd n (., ux | uy, uz). The last node of an odd-sized field
// reads its uz alone, so no byte past the array is read. u must be 16-byte aligned
// (GpuImmersedBoundary::advance checks; cudaMalloc gives 256).
struct PackedVelocityPairs {
  const Vec3* u;
  Grid g;
  __device__ __forceinline__ Vec3 operator()(int x, int y, int z) const {
    const std::size_t n = g.index(x, y, z);
    const bool odd = n & 1u;
    const double* p = reinterpret_cast<const double*>(u) + 3 * n;
    const double2* q = reinterpret_cast<const double2*>(p - (odd ? 1 : 0));
    const double2 a = __ldg(q);
    const double2 b = (!odd && n + 1 == g.nodes()) ? make_double2(__ldg(p + 2), 0.0) : __ldg(q + 1);
    return odd ? Vec3{a.y, b.x, b.y} : Vec3{a.x, a.y, b.x};
  }
};

// X_m <- Euler / RK4 step on the frozen field (k1..k4 in the order of advance_position):
// reference/ibm_node_update.cpp. In place: each thread reads and writes only its marker.
// Vel: ibm::LatticeVelocityOf<Vec3> (three 8-byte loads a node) or
// ibm::LatticeVelocityAt<PackedVelocityPairs>.
template <class Vel>
__device__ __forceinline__ void advance_marker(const Vel& vel, ibm::NodeIntegrator integrator, double dt,
                                               Vec3* __restrict__ X, int M) {
  const int m = blockIdx.x * blockDim.x + threadIdx.x;
  if (m >= M) return;
  X[m] = ibm::advance_position(X[m], dt, integrator, vel);
}

template <class Vel>
__global__ void __launch_bounds__(kMarkerBlock)
advance(Vel vel, ibm::NodeIntegrator integrator, double dt, Vec3* __restrict__ X, int M) {
  advance_marker(vel, integrator, dt, X, M);
}

// The same with registers for kMinBlocks blocks per SM (GpuImmersedBoundary::set_node_update_blocks):
// 128 a thread at 4 blocks, 64 at 8, against advance's 136 on sm_90. The same arithmetic.
template <int kMinBlocks, class Vel>
__global__ void __launch_bounds__(kMarkerBlock, kMinBlocks)
advance_capped(Vel vel, ibm::NodeIntegrator integrator, double dt, Vec3* __restrict__ X, int M) {
  advance_marker(vel, integrator, dt, X, M);
}

// ---- per-slot kernels: thread (m, k) handles stencil entry k of marker m --------------------

// The block's kSlotMarkers stencils are built once (spreading_stencil with the wall rule, 4
// threads) into shared memory; then each of the 64 threads of a marker takes its entry k
// (stencil_node: the mirror row) and hands (m, slot = 64 m + k, entry) to op. Consecutive threads write
// consecutive slots (coalesced).
template <class Op>
__global__ void __launch_bounds__(kSlotBlock) for_each_slot(const Vec3* __restrict__ X, int M, Grid g,
                                                            ibm::WallSpreading rule, ibm::DeltaKernel kernel,
                                                            Op op) {
  static_assert(sizeof(ibm::MarkerStencil) % sizeof(double) == 0 && alignof(ibm::MarkerStencil) <= alignof(double),
                "MarkerStencil must fit shared storage of doubles");
  __shared__ double raw[kSlotMarkers * sizeof(ibm::MarkerStencil) / sizeof(double)];
  ibm::MarkerStencil* st = reinterpret_cast<ibm::MarkerStencil*>(raw);
  const int first = blockIdx.x * kSlotMarkers;
  if (threadIdx.x < kSlotMarkers && first + static_cast<int>(threadIdx.x) < M)
    st[threadIdx.x] = ibm::spreading_stencil(X[first + threadIdx.x], g.ny, rule, kernel);
  __syncthreads();
  const int local = threadIdx.x / ibm::kStencilNodes, k = threadIdx.x % ibm::kStencilNodes;
  const int m = first + local;
  if (m >= M) return;
  const std::uint32_t slot = static_cast<std::uint32_t>(ibm::kStencilNodes) * static_cast<std::uint32_t>(m) + k;
  op(m, slot, ibm::stencil_node(st[local], g, k));
}

// Step 1 of the gather (reference ForceSpreader::spread, "1. Contributions"): key = node and the
// weight D per slot; the values (slots, ascending with the array position, which the stable sort
// keeps within a node) are a persistent identity array (iota, written once per size).
struct WriteContribution {
  std::uint32_t* key;
  double* D;
  __device__ void operator()(int, std::uint32_t s, const ibm::StencilNode& e) const {
    key[s] = static_cast<std::uint32_t>(e.node);
    D[s] = e.D;
  }
};

__global__ void __launch_bounds__(kMarkerBlock) iota(std::uint32_t* __restrict__ a, int n) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) a[i] = static_cast<std::uint32_t>(i);
}

// Atomic path, step 1: acc(x_n) += q(D F_m), 64-bit integer atomics into a zeroed accumulator
// (3 N, SoA). Integer sums are exact, so the schedule does not change the result.
struct AtomicSpread {
  const Vec3* F;
  unsigned long long* acc;
  std::size_t N;
  const ibm::FixedScale* scale;
  __device__ void operator()(int m, std::uint32_t, const ibm::StencilNode& e) const {
    const ibm::FixedForce q = ibm::quantized_contribution(e.D, F[m], *scale);
    atomicAdd(acc + e.node, static_cast<unsigned long long>(q.x));
    atomicAdd(acc + N + e.node, static_cast<unsigned long long>(q.y));
    atomicAdd(acc + 2 * N + e.node, static_cast<unsigned long long>(q.z));
  }
};

// Atomic path, step 2: each touched node's sum to the field, and the accumulator back to zero.
// The first of a node's entries takes the sum (atomicExch); the others find 0 and write
// nothing (a zero sum leaves the cleared 0.0, the reference's dequantize(0)).
struct FixedToField {
  unsigned long long* acc;
  double* field;
  std::size_t N;
  const ibm::FixedScale* scale;
  __device__ void operator()(int, std::uint32_t, const ibm::StencilNode& e) const {
    const ibm::FixedScale sc = *scale;
    for (int a = 0; a < 3; ++a) {
      const std::size_t i = a * N + e.node;
      const unsigned long long v = atomicExch(acc + i, 0ull);
      if (!sc.finite || v != 0) field[i] = ibm::dequantize(static_cast<std::uint64_t>(v), sc);
    }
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
// [start[r], start[r + 1]) (the last run ends at n); it adds their D F_m in fixed point with
// the reference's function (gather_node_force).
// *T (number of touched nodes) is read on the device: the launch covers an upper bound.
__global__ void __launch_bounds__(kRunBlock)
gather_runs(const std::uint32_t* __restrict__ node, const std::uint32_t* __restrict__ start,
            const int* __restrict__ T, int n, const std::uint32_t* __restrict__ sorted_slot,
            const double* __restrict__ D, const Vec3* __restrict__ F, const ibm::FixedScale* __restrict__ scale,
            std::size_t N, double* __restrict__ field) {
  const int r = blockIdx.x * blockDim.x + threadIdx.x;
  const int runs = *T;
  if (r >= runs) return;
  const int end = r + 1 < runs ? static_cast<int>(start[r + 1]) : n;
  const Vec3 f = ibm::gather_node_force(sorted_slot, start[r], static_cast<std::size_t>(end), D, F, *scale);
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
