// Before any include: core functions are always inlined into the target clones below
// (core/platform.hpp explains why).
#define RBC_FORCE_INLINE_CORE 1

#include "cpu/row_collision.hpp"

#include "core/lbm/collision.hpp"
#include "cpu/simd_pack.hpp"

#include <immintrin.h>

#include <cstdint>

namespace rbc::cpu {

namespace {
using d3q19::Q;

// Nodes x..x+W-1 at a time: T = Pack4 (W = 4) for the body, T = double (W = 1) for the tail.
// always_inline: the body must be compiled inside each target clone below.
template <bool kForce, bool kTrt, bool kMoments, class T>
__attribute__((always_inline)) inline void collide_nodes(const RowCollision& r, int x) {
  const T zero{};
  T f[Q];
  RBC_UNROLL
  for (int i = 0; i < Q; ++i) f[i] = load_value(r.fin[i] + x, zero);
  const T tau = load_value(r.tau + x, zero);
  const T Fx = kForce ? load_value(r.Fx + x, zero) : zero;
  const T Fy = kForce ? load_value(r.Fy + x, zero) : zero;
  const T Fz = kForce ? load_value(r.Fz + x, zero) : zero;
  lbm::collide<kForce, kTrt>(f, tau, r.Lambda, Fx, Fy, Fz);
  RBC_UNROLL
  for (int i = 0; i < Q; ++i) store_value(r.fout + static_cast<std::size_t>(i) * r.nx + x, f[i]);
  if (kMoments) {  // the fields FluidSolver::macroscopic returns, while f* is in registers
    const lbm::NodeMoments<T> m = lbm::moments_post_collision(f, Fx, Fy, Fz);
    store_value(r.rho + x, m.rho);
    store_value(r.ux + x, m.ux);
    store_value(r.uy + x, m.uy);
    store_value(r.uz + x, m.uz);
  }
}

template <bool kForce, bool kTrt, bool kMoments>
__attribute__((always_inline)) inline void collide_row_impl(const RowCollision& r) {
  int x = 0;
  for (; x + kPackWidth <= r.nx; x += kPackWidth) collide_nodes<kForce, kTrt, kMoments, Pack4>(r, x);
  for (; x < r.nx; ++x) collide_nodes<kForce, kTrt, kMoments, double>(r, x);
}

// Copy one collided row to the next lattice with non-temporal stores, one direction at a time,
// so each store stream fills whole cache lines. (Storing the 19 directions node by node instead
// left 19 partly written lines open at once and took half of the step's time.) Copies only:
// the bits are those of fout. Two versions, chosen at run time (GCC function multiversioning).
__attribute__((target("default"))) void stream_row(const double* src, double* dst, int n) {
  int k = 0;
  if ((reinterpret_cast<std::uintptr_t>(dst) & 15u) == 0)
    for (; k + 2 <= n; k += 2) _mm_stream_pd(dst + k, _mm_loadu_pd(src + k));
  for (; k < n; ++k) dst[k] = src[k];
}
__attribute__((target("avx"))) void stream_row(const double* src, double* dst, int n) {
  int k = 0;
  if ((reinterpret_cast<std::uintptr_t>(dst) & 31u) == 0)
    for (; k + 4 <= n; k += 4) _mm256_stream_pd(dst + k, _mm256_loadu_pd(src + k));
  else if ((reinterpret_cast<std::uintptr_t>(dst) & 15u) == 0)
    for (; k + 2 <= n; k += 2) _mm_stream_pd(dst + k, _mm_loadu_pd(src + k));
  for (; k < n; ++k) dst[k] = src[k];
}
}  // namespace

// No SIMD-pack value may cross a function boundary between code compiled for different targets
// (their vector-argument ABIs differ): the core functions are always_inline here
// (RBC_FORCE_INLINE_CORE) and flatten inlines the rest.
namespace detail {
#define RBC_ROW_CLONES __attribute__((target_clones("arch=x86-64-v4", "default"), flatten))
RBC_ROW_CLONES void collide_row_plain(const RowCollision& r) { collide_row_impl<false, false, false>(r); }
RBC_ROW_CLONES void collide_row_forced(const RowCollision& r) { collide_row_impl<true, false, false>(r); }
RBC_ROW_CLONES void collide_row_plain_moments(const RowCollision& r) { collide_row_impl<false, false, true>(r); }
RBC_ROW_CLONES void collide_row_forced_moments(const RowCollision& r) { collide_row_impl<true, false, true>(r); }
RBC_ROW_CLONES void collide_row_plain_trt(const RowCollision& r) { collide_row_impl<false, true, false>(r); }
RBC_ROW_CLONES void collide_row_forced_trt(const RowCollision& r) { collide_row_impl<true, true, false>(r); }
RBC_ROW_CLONES void collide_row_plain_moments_trt(const RowCollision& r) { collide_row_impl<false, true, true>(r); }
RBC_ROW_CLONES void collide_row_forced_moments_trt(const RowCollision& r) { collide_row_impl<true, true, true>(r); }
#undef RBC_ROW_CLONES
}  // namespace detail

void collide_row(const RowCollision& r, bool force) {
  const bool moments = r.rho != nullptr;
  if (r.trt && force)
    moments ? detail::collide_row_forced_moments_trt(r) : detail::collide_row_forced_trt(r);
  else if (r.trt)
    moments ? detail::collide_row_plain_moments_trt(r) : detail::collide_row_plain_trt(r);
  else if (force)
    moments ? detail::collide_row_forced_moments(r) : detail::collide_row_forced(r);
  else
    moments ? detail::collide_row_plain_moments(r) : detail::collide_row_plain(r);
  for (int i = 0; i < Q; ++i) stream_row(r.fout + static_cast<std::size_t>(i) * r.nx, r.out + i * r.N, r.nx);
}

}  // namespace rbc::cpu
