#pragma once
// CUDA kernels of the fluid stages: a thread per node (or per few nodes of a row), x fastest
// (coalesced SoA rows).
// They call the same core/ functions as reference/lbm_solver.cpp; only loops and layout
// differ. S is the storage type (double, or float for the FP32-storage variant; the stored value
// is core/lbm/population_storage.hpp's).
#include <cuda_runtime.h>

#include <type_traits>

#include "core/lbm/bgk_shifted.hpp"
#include "core/lbm/collision.hpp"
#include "core/lbm/d3q19.hpp"
#include "core/lbm/grid.hpp"
#include "core/lbm/moving_wall.hpp"
#include "core/lbm/population_storage.hpp"
#include "core/vec3.hpp"

namespace rbc::gpu {

struct StepParams {
  Grid g;
  double tau0;
  const double* tau;  // per-node field, or nullptr (uniform tau0)
  double Lambda;      // TRT's magic parameter (kTrt launches)
  const double* F;    // SoA force field, or nullptr (uniform Fu)
  double Fux, Fuy, Fuz;
  double uw_top, uw_bottom;
  double* wall_m;     // SoA [3][2 nz nx]: momentum each wall node's links gave the fluid
  Vec3* u;            // packed velocity u[n] of the new populations (kMacro), as macroscopic() below
};

// Fused pull streaming (periodic x, z; moving-wall bounce-back in y) + BGK or TRT collision
// with Guo forcing (core/lbm/collision.hpp) of the node (x, y, z).
// kMacro: also write u of the new populations (the macroscopic kernel's arithmetic, on the
// values as stored), so coupled runs need no second pass over the lattice.
// kFp32Arith (FP32 storage and BGK only): the arithmetic in float as well, on the stored shifted
// populations g_i = f_i - w_i themselves (core/lbm/bgk_shifted.hpp); the moving-wall rule is the
// same on g, since w_i = w_opp(i). Otherwise the arithmetic is FP64 on f_i (the reference's).
template <class S, bool kFp32Arith>
__device__ __forceinline__ auto loaded_for_arithmetic(S s, int i) {
  if constexpr (kFp32Arith)
    return s;
  else
    return lbm::loaded_population(s, i);
}

template <class S, bool kForce, bool kMacro, bool kTrt, bool kFp32Arith = false>
__device__ __forceinline__ void stream_collide_node(const S* __restrict__ f_old, S* __restrict__ f_new,
                                                    const StepParams& p, int x, int y, int z) {
  static_assert(!kFp32Arith || (std::is_same_v<S, float> && !kTrt), "FP32 arithmetic: FP32 storage and BGK");
  using namespace d3q19;
  using A = std::conditional_t<kFp32Arith, float, double>;  // the arithmetic
  const int nx = p.g.nx, ny = p.g.ny, nz = p.g.nz;
  const std::size_t N = p.g.nodes(), n = p.g.index(x, y, z);
  A f[Q];
  RBC_UNROLL
  for (int i = 0; i < Q; ++i) {
    const int ys = y - c(i, 1);
    if (ys < 0 || ys >= ny) {
      const double uw = ys >= ny ? p.uw_top : p.uw_bottom;
      const double f_opp = loaded_for_arithmetic<S, kFp32Arith>(f_old[opp(i) * N + n], opp(i));
      f[i] = static_cast<A>(lbm::bounce_back_moving(i, f_opp, 0.0, 0.0, uw));
    } else {
      int xs = x - c(i, 0), zs = z - c(i, 2);
      xs = xs < 0 ? xs + nx : (xs >= nx ? xs - nx : xs);
      zs = zs < 0 ? zs + nz : (zs >= nz ? zs - nz : zs);
      f[i] = loaded_for_arithmetic<S, kFp32Arith>(f_old[i * N + p.g.index(xs, ys, zs)], i);
    }
  }
  if (y == 0 || y == ny - 1) {  // momentum exchange of this node's wall links
    const int dir = y == ny - 1 ? +1 : -1;
    const double uw = dir > 0 ? p.uw_top : p.uw_bottom;
    double fp[Q];
    RBC_UNROLL
    for (int j = 0; j < Q; ++j) fp[j] = c(j, 1) == dir ? lbm::loaded_population(f_old[j * N + n], j) : 0.0;  // toward the wall
    const lbm::Momentum m = lbm::wall_link_momentum(fp, dir, 0.0, 0.0, uw);
    const std::size_t M = 2 * static_cast<std::size_t>(nz) * nx;
    const std::size_t r = (2 * static_cast<std::size_t>(z) + (dir > 0 ? 0 : 1)) * nx + x;
    p.wall_m[r] = m.x;
    p.wall_m[M + r] = m.y;
    p.wall_m[2 * M + r] = m.z;
  }
  const double tau = p.tau ? p.tau[n] : p.tau0;
  if constexpr (kFp32Arith) {
    const float Fx = kForce ? static_cast<float>(p.F ? p.F[n] : p.Fux) : 0.0f;
    const float Fy = kForce ? static_cast<float>(p.F ? p.F[N + n] : p.Fuy) : 0.0f;
    const float Fz = kForce ? static_cast<float>(p.F ? p.F[2 * N + n] : p.Fuz) : 0.0f;
    lbm::collide_bgk_shifted<kForce>(f, static_cast<float>(tau), Fx, Fy, Fz);
    RBC_UNROLL
    for (int i = 0; i < Q; ++i) f_new[i * N + n] = f[i];  // g_i*, as stored
    if (kMacro) {
      const auto m = lbm::moments_post_collision_shifted<float>(f, Fx, Fy, Fz);
      p.u[n] = Vec3{m.ux, m.uy, m.uz};
    }
  } else {
    if (kForce) {
      const double Fx = p.F ? p.F[n] : p.Fux, Fy = p.F ? p.F[N + n] : p.Fuy, Fz = p.F ? p.F[2 * N + n] : p.Fuz;
      lbm::collide<true, kTrt, double>(f, tau, p.Lambda, Fx, Fy, Fz);
    } else {
      lbm::collide<false, kTrt, double>(f, tau, p.Lambda, 0.0, 0.0, 0.0);
    }
    RBC_UNROLL
    for (int i = 0; i < Q; ++i) f_new[i * N + n] = lbm::stored_population<S>(f[i], i);
    if (kMacro) {
      const double Fx = p.F ? p.F[n] : p.Fux, Fy = p.F ? p.F[N + n] : p.Fuy, Fz = p.F ? p.F[2 * N + n] : p.Fuz;
      double fs[Q];
      RBC_UNROLL
      for (int i = 0; i < Q; ++i) fs[i] = lbm::loaded_population(lbm::stored_population<S>(f[i], i), i);
      const auto m = lbm::moments_post_collision<double>(fs, Fx, Fy, Fz);
      p.u[n] = Vec3{m.ux, m.uy, m.uz};
    }
  }
}

// How the step is launched: threads per block (x), the blocks per SM the register budget must
// allow (__launch_bounds__'s second argument; 1 leaves the compiler free), and the nodes of a
// row each thread updates (x, x + kBlock, ...). The solver uses the default; benchmarks/
// bench_gpu_lbm.cu times the others (docs/gpu-performance.md "Performance"). Every shape gives the same bits.
template <int kBlock_ = 128, int kMinBlocks_ = 1, int kNodesPerThread_ = 1>
struct LaunchShape {
  static constexpr int kBlock = kBlock_, kMinBlocks = kMinBlocks_, kNodesPerThread = kNodesPerThread_;
  static dim3 block() { return dim3(kBlock); }
  static dim3 grid(const Grid& g) {
    const int per_block = kBlock * kNodesPerThread;
    return dim3((g.nx + per_block - 1) / per_block, g.ny, g.nz);
  }
};
using DefaultShape = LaunchShape<>;
// The solver's shape per storage type. FP32 storage asks for 8 blocks of 128 per SM (at most 64
// registers a thread): on an H100 the bare step went from 7,684 to 10,703 MLUPS with the same
// bits (docs/gpu.md, "FP32 storage"); FP64 stays at the default, within 3% of the copy kernel.
template <class S>
struct SolverShape {
  using type = DefaultShape;
};
template <>
struct SolverShape<float> {
  using type = LaunchShape<128, 8, 1>;
};

// One thread per node (or kNodesPerThread nodes of a row), x fastest (coalesced SoA rows).
template <class S, bool kForce, bool kMacro = false, bool kTrt = false, class Shape = DefaultShape,
          bool kFp32Arith = false>
__global__ void __launch_bounds__(Shape::kBlock, Shape::kMinBlocks)
    stream_collide(const S* __restrict__ f_old, S* __restrict__ f_new, StepParams p) {
  const int x0 = blockIdx.x * (Shape::kBlock * Shape::kNodesPerThread) + threadIdx.x;
  RBC_UNROLL
  for (int k = 0; k < Shape::kNodesPerThread; ++k) {
    const int x = x0 + k * Shape::kBlock;
    if (x < p.g.nx)
      stream_collide_node<S, kForce, kMacro, kTrt, kFp32Arith>(f_old, f_new, p, x, blockIdx.y, blockIdx.z);
  }
}

// Sum each wall row over x in ascending order (same order as the reference). Static: this
// header is included by the solver and by benchmarks/bench_gpu_lbm.cu.
static __global__ void wall_row_sums(const double* __restrict__ wall_m, int nx, int rows, double* __restrict__ out) {
  const int r = blockIdx.x * blockDim.x + threadIdx.x;
  if (r >= rows) return;
  const std::size_t M = static_cast<std::size_t>(rows) * nx;
  double ax = 0, ay = 0, az = 0;
  for (int x = 0; x < nx; ++x) {
    const std::size_t k = static_cast<std::size_t>(r) * nx + x;
    ax += wall_m[k];
    ay += wall_m[M + k];
    az += wall_m[2 * M + k];
  }
  out[3 * r] = ax;
  out[3 * r + 1] = ay;
  out[3 * r + 2] = az;
}

// rho and u at the current time from the stored post-collision populations: rho and SoA u
// (the FluidSolver interface's layout), or only the packed u[n] (rho == nullptr, packed != nullptr;
// DeviceFluid::device_velocity).
template <class S>
__global__ void macroscopic(const S* __restrict__ f, StepParams p, double* __restrict__ rho, double* __restrict__ u,
                            Vec3* __restrict__ packed = nullptr) {
  const std::size_t N = p.g.nodes();
  const std::size_t n = blockIdx.x * static_cast<std::size_t>(blockDim.x) + threadIdx.x;
  if (n >= N) return;
  double fl[d3q19::Q];
  RBC_UNROLL
  for (int i = 0; i < d3q19::Q; ++i) fl[i] = lbm::loaded_population(f[i * N + n], i);
  const double Fx = p.F ? p.F[n] : p.Fux, Fy = p.F ? p.F[N + n] : p.Fuy, Fz = p.F ? p.F[2 * N + n] : p.Fuz;
  const auto m = lbm::moments_post_collision<double>(fl, Fx, Fy, Fz);
  if (packed) {
    packed[n] = Vec3{m.ux, m.uy, m.uz};
    return;
  }
  rho[n] = m.rho;
  u[n] = m.ux;
  u[N + n] = m.uy;
  u[2 * N + n] = m.uz;
}

}  // namespace rbc::gpu
