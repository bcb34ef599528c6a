#pragma once
// Peskin's standard 4-point delta function (Peskin 2002, Acta Numerica 11, eq. 6.27), lattice
// units (dx = 1), the alternative to the paper's cosine kernel (scene key cells.delta_kernel,
// decision 49):
//   phi(r) = (3 - 2|r| + sqrt(1 + 4|r| - 4 r^2)) / 8     for |r| <= 1,
//   phi(r) = (5 - 2|r| - sqrt(-7 + 12|r| - 4 r^2)) / 8   for 1 <= |r| <= 2,   0 beyond.
// It satisfies the cosine kernel's conditions (sum_j phi = 1, even and odd sums 1/2,
// sum_j phi^2 = 3/8) and, unlike it, the first-moment condition sum_j (r - j) phi(r - j) = 0:
// a linear velocity field is interpolated exactly, which stops the mesh-scale swing of a
// tank-treading membrane finer than the lattice (docs/stability.md, "Why a stable capsule's D
// swings").
//
// The four weights of a stencil at offset s in [0, 1] (nodes at r_k = k - 1 - s, as
// stencil_cosine4) share one root q = sqrt(1 + 4 s - 4 s^2): substituting |r_k| into the two
// branches gives
//   w0 = (3 - 2s - q)/8,  w1 = (3 - 2s + q)/8,  w2 = (1 + 2s + q)/8,  w3 = (1 + 2s - q)/8,
// and the two differences are rewritten by (a - q)(a + q) = a^2 - q^2, which keeps full relative
// accuracy where w0 -> 0 (s -> 1) and w3 -> 0 (s -> 0):
//   w0 = (1 - s)^2 / (3 - 2s + q),   w3 = s^2 / (1 + 2s + q).
// sqrt and division round correctly on the host and on the device, so both get the same bits.
#include <cmath>

#include "core/platform.hpp"

namespace rbc::ibm {

// 1-D factor phi(r) (host-side reference for the tests: the stencil uses peskin4_weights).
inline double phi_peskin4(double r) {
  const double a = std::fabs(r);
  if (!(a < 2.0)) return 0.0;  // NaN gives 0 too
  if (a <= 1.0) return 0.125 * (3.0 - 2.0 * a + std::sqrt(1.0 + 4.0 * a - 4.0 * a * a));
  return 0.125 * (5.0 - 2.0 * a - std::sqrt(-7.0 + 12.0 * a - 4.0 * a * a));
}

// The four weights w[k] = phi(k - 1 - s) for s in [0, 1] (the closed forms above).
RBC_HD_INLINE void peskin4_weights(double s, double* w) {
  const double q = sqrt(1.0 + 4.0 * s - 4.0 * (s * s));
  const double lo = 3.0 - 2.0 * s + q, hi = 1.0 + 2.0 * s + q;
  const double t = 1.0 - s;
  w[0] = (t * t) / lo;
  w[1] = 0.125 * lo;
  w[2] = 0.125 * hi;
  w[3] = (s * s) / hi;
}

}  // namespace rbc::ibm
