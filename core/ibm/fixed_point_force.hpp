#pragma once
// Spreading in 64-bit fixed point (eq. delta_f, f(x_n) = sum_m F_m D(x_n - X_m); decision 38).
// Each contribution D F_m,a is rounded once to an integer multiple of 2^-e; a node's force is
// the integer sum of its contributions, converted back once. Integer addition is exact and
// associative (mod 2^64), so every traversal gives the same bits: the reference's gather, GPU
// atomics, shared-memory tiles, any thread count. The idea is AMBER's SPFP force accumulation
// (Le Grand, Goetz & Walker 2013, Comput. Phys. Commun. 184, 374).
//
// Scale (fixed_scale): B = Fmax W with Fmax = max |F_m,a| and W a bound on the total weight of
// the markers that reach one node (reach_bound, core/ibm/marker_bins.hpp); e is the largest
// integer with 2^e B < 2^62. A node's exact sum is then below 2^62 in magnitude, and its
// rounded sum below 2^62 + (its contributions) / 2 < 2^63: no overflow, even in a pile-up.
// Error: each contribution moves by at most 2^-(e+1) <= B 2^-63, the conversion back rounds
// once (relative 2^-53). W is about 100 in a dense suspension: about 1e-17 Fmax per
// contribution, the size of a double sum's rounding.
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#if defined(__SSE2__) && defined(__x86_64__) && !defined(__CUDA_ARCH__)
#include <emmintrin.h>
#endif

#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::ibm {

struct FixedScale {
  int e = 0;           // contributions in units of 2^-e
  bool finite = true;  // false when some F is inf or NaN: the spread field is NaN there
  bool pow2 = false;   // 2^e and 2^-e are normal doubles (up, down): scale by one multiply
  double up = 1, down = 1;
};

// e = 62 - x for Fmax W = f 2^x, f in [0.5, 1) (so 2^e Fmax W < 2^62); Fmax W = 0 gives e = 62.
RBC_HD_INLINE FixedScale fixed_scale(double Fmax, double W) {
  FixedScale s;
  if (!(Fmax <= DBL_MAX)) {  // inf or NaN
    s.finite = false;
    return s;
  }
  int x = 0;
  (void)frexp(Fmax * W, &x);
  s.e = 62 - x;
  s.pow2 = s.e >= -1022 && s.e <= 1022;
  if (s.pow2) s.up = ldexp(1.0, s.e), s.down = ldexp(1.0, -s.e);
  return s;
}

RBC_HD_INLINE double quiet_nan() {
#if defined(__CUDA_ARCH__)
  return __longlong_as_double(0x7ff8000000000000LL);
#else
  return std::numeric_limits<double>::quiet_NaN();
#endif
}

// x rounded to the nearest integer, ties to even (|x| < 2^63), as llrint in the default
// rounding mode: one conversion instruction on the device and on x86-64 (cvtsd2si rounds by
// MXCSR, round-to-nearest-even unless a program changes it); elsewhere truncation, then the
// exact fractional part decides.
RBC_HD_INLINE std::int64_t round_half_even(double x) {
#if defined(__CUDA_ARCH__)
  return __double2ll_rn(x);
#elif defined(__SSE2__) && defined(__x86_64__)
  return _mm_cvtsd_si64(_mm_set_sd(x));
#else
  std::int64_t r = static_cast<std::int64_t>(x);  // toward zero
  const double f = x - static_cast<double>(r);     // exact: the fraction bits of x
  if (f > 0.5 || (f == 0.5 && (r & 1))) ++r;
  else if (f < -0.5 || (f == -0.5 && (r & 1))) --r;
  return r;
#endif
}

// v 2^e (exact: a power-of-two scaling that cannot overflow here), rounded to an integer, as
// its two's-complement bits. A multiply by 2^e and ldexp round alike (both are correctly rounded).
RBC_HD_INLINE std::uint64_t quantize(double v, const FixedScale& s) {
  if (!s.finite) return 0;
  return static_cast<std::uint64_t>(round_half_even(s.pow2 ? v * s.up : ldexp(v, s.e)));
}

// The double nearest the integer sum q (two's-complement bits), times 2^-e.
RBC_HD_INLINE double dequantize(std::uint64_t q, const FixedScale& s) {
  if (!s.finite) return quiet_nan();
  const std::int64_t i = static_cast<std::int64_t>(q);  // modular (two's complement)
#if defined(__CUDA_ARCH__)
  const double d = __ll2double_rn(i);
#else
  const double d = static_cast<double>(i);
#endif
  return s.pow2 ? d * s.down : ldexp(d, -s.e);
}

// One contribution D F_m (eq. delta_f) in fixed point: q_a = round(2^e (D F_m,a)).
struct FixedForce {
  std::uint64_t x = 0, y = 0, z = 0;
};

RBC_HD_INLINE FixedForce quantized_contribution(double D, Vec3 Fm, const FixedScale& s) {
  return {quantize(D * Fm.x, s), quantize(D * Fm.y, s), quantize(D * Fm.z, s)};
}

RBC_HD_INLINE void add_fixed(FixedForce& acc, const FixedForce& q) {
  acc.x += q.x;  // unsigned: wraps mod 2^64, exact for the bounded sums above
  acc.y += q.y;
  acc.z += q.z;
}

RBC_HD_INLINE Vec3 dequantize(const FixedForce& q, const FixedScale& s) {
  return {dequantize(q.x, s), dequantize(q.y, s), dequantize(q.z, s)};
}

// A fixed-point sum held as two 32-bit words (lo, hi), for a GPU whose 64-bit shared-memory
// atomic add is a compare-and-swap loop while the 32-bit one is a single instruction
// (gpu/gpu_tiled_spreading.cu). Adding q = q_hi 2^32 + q_lo adds q_lo to lo (mod 2^32); the
// carry out of that add follows from lo's value just before it (what the atomic returns), and
// hi gets q_hi + carry (mod 2^32). The pair then holds the sum mod 2^64 exactly, in any order.
struct SplitWords {
  std::uint32_t lo = 0, hi = 0;
};

RBC_HD_INLINE SplitWords split_words(std::uint64_t q) {
  return {static_cast<std::uint32_t>(q), static_cast<std::uint32_t>(q >> 32)};
}

// 1 when lo_before + add wraps past 2^32.
RBC_HD_INLINE std::uint32_t carry_out(std::uint32_t lo_before, std::uint32_t add) {
  return static_cast<std::uint32_t>(lo_before + add) < add ? 1u : 0u;
}

RBC_HD_INLINE std::uint64_t join_words(std::uint32_t lo, std::uint32_t hi) {
  return (static_cast<std::uint64_t>(hi) << 32) | lo;
}

// A fixed-point sum held as four 32-bit sums of 16-bit digits, for shared-memory atomics whose
// value is never read back (gpu/gpu_tiled_spreading.cu, SharedAccumulator::digits16): with
// q = d_0 + d_1 2^16 + d_2 2^32 + d_3 2^48 (0 <= d_k < 2^16, the two's-complement bits), word k
// adds d_k of every contribution. Fewer than 2^16 contributions keep each word below 2^32, so no
// word wraps and w_0 + w_1 2^16 + w_2 2^32 + w_3 2^48 (mod 2^64) is the sum mod 2^64 exactly, in
// any order: the same bits as the 64-bit sum.
constexpr int kDigitWords = 4;
constexpr long long kDigitTermsMax = 1LL << 16;  // a sum of digits holds fewer terms than this

RBC_HD_INLINE std::uint32_t digit16(std::uint64_t q, int k) { return static_cast<std::uint32_t>((q >> (16 * k)) & 0xffffu); }

RBC_HD_INLINE std::uint64_t join_digits(std::uint32_t w0, std::uint32_t w1, std::uint32_t w2, std::uint32_t w3) {
  return static_cast<std::uint64_t>(w0) + (static_cast<std::uint64_t>(w1) << 16) +
         (static_cast<std::uint64_t>(w2) << 32) + (static_cast<std::uint64_t>(w3) << 48);
}

// |F_m|_inf = max_a |F_m,a|, NaN if a component is NaN. The scale takes the maximum over the
// markers (any order gives the same value); an inf or NaN makes it non-finite (fixed_scale).
RBC_HD_INLINE double max_abs_component(Vec3 F) {
  const double ax = fabs(F.x), ay = fabs(F.y), az = fabs(F.z);
  if (ax != ax) return ax;  // fmax would drop a NaN
  if (ay != ay) return ay;
  if (az != az) return az;
  return fmax(ax, fmax(ay, az));
}

}  // namespace rbc::ibm

#include <vector>

namespace rbc::ibm {

// The scale's Fmax over all markers (host): max |F_m|_inf, or +inf if any component is inf or
// NaN, so that fixed_scale makes the whole call non-finite.
inline double force_maximum(const std::vector<Vec3>& F) {
  double Fmax = 0;
  for (const Vec3& f : F) {
    const double a = max_abs_component(f);
    if (!(a <= DBL_MAX)) return HUGE_VAL;
    Fmax = fmax(Fmax, a);
  }
  return Fmax;
}

}  // namespace rbc::ibm
