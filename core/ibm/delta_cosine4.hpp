#pragma once
// Peskin's 4-point cosine delta function, paper eq. (delta_f), lattice units (dx = 1):
//   D(x) = phi(x) phi(y) phi(z),  phi(r) = (1 + cos(pi r / 2)) / 4  for |r| <= 2, else 0
// (the paper's 1/64 is (1/4)^3). Evaluated as phi(r) = cos^2(pi r / 4) / 2 (half-angle
// identity), which keeps full relative accuracy where phi -> 0 at |r| -> 2; the cosine is the
// project's own polynomial (trig_pio4.hpp), so host and device round alike.
//
// Properties (docs/method/03-immersed-boundary.md, tested in test_delta_cosine4.cpp):
//   sum_j phi(r - j) = 1, sum over even j = sum over odd j = 1/2, sum_j phi^2 = 3/8, exactly;
//   the first moment sum_j (r - j) phi(r - j) is NOT zero for this kernel (Peskin 2002,
//   sec. 6, the cosine kernel only satisfies the zeroth-moment conditions): it is the closed
//   form first_moment_cosine4(s) below, |m| <= 0.0211, zero when the marker sits on a node
//   (s = 0) or half-way between two nodes (s = 1/2).
#include <cmath>

#include "core/ibm/trig_pio4.hpp"
#include "core/platform.hpp"

namespace rbc::ibm {

constexpr double kPio4 = 7.85398163397448309616e-01;  // pi/4 rounded to double

// cos(pi t / 4) for |t| <= 2 (reduced to |x| <= pi/4 by symmetry: for |t| > 1,
// cos(pi t/4) = sin(pi (2 - |t|)/4); 2 - |t| is exact there, Sterbenz).
RBC_HD_INLINE double cos_quarter_pi(double t) {
  const double a = t < 0 ? -t : t;
  return a <= 1.0 ? cos_pio4(kPio4 * a) : sin_pio4(kPio4 * (2.0 - a));
}

// 1-D factor phi(r) of eq. (delta_f).
RBC_HD_INLINE double phi_cosine4(double r) {
  if (!(r > -2.0 && r < 2.0)) return 0.0;  // phi(+-2) = 0 exactly; NaN gives 0 too
  const double c = cos_quarter_pi(r);
  return 0.5 * (c * c);
}

// The 4 lattice nodes of one axis within the support of a marker at coordinate X (node i at
// position i + 0.5; first may be negative or >= n: the caller wraps or mirrors it).
// first = floor(X - 1.5), s = X - 1.5 - first in [0, 1] (s = 1 only by rounding, for X a
// hair below a half-integer: the same weights shifted by one node, w[0] = 0); node first + k lies at distance
// r_k = (first + k + 0.5) - X = k - 1 - s, so w[k] = phi(k - 1 - s). For s = 0 the fourth node
// sits at r = 2 and gets weight 0 (kept so every stencil has 4 nodes).
struct Stencil1D {
  int first = 0;
  double s = 0;  // offset of X from node first + 1 (position first + 1.5), see above
  double w[4] = {0, 0, 0, 0};
};

// The stencil's first node and offset s, without weights (every kernel's stencil starts here).
RBC_HD_INLINE Stencil1D stencil_origin(double X) {
  Stencil1D st;
  // s = X - (first + 1.5) is exact (Sterbenz) for |X| >= 2, unlike (X - 1.5) - first, which
  // rounds when X - 1.5 crosses a binade. X - 1.5 only picks first; if its rounding crossed an
  // integer, s comes out negative and first is one too large.
  double f = floor(X - 1.5);
  double s = X - (f + 1.5);
  if (s < 0) {
    f -= 1.0;
    s = X - (f + 1.5);
  }
  st.first = static_cast<int>(f);
  st.s = s;
  return st;
}

RBC_HD_INLINE Stencil1D stencil_cosine4(double X) {
  Stencil1D st = stencil_origin(X);
  RBC_UNROLL
  for (int k = 0; k < 4; ++k) st.w[k] = phi_cosine4((k - 1) - st.s);
  return st;
}

// Closed form of the first moment of the 4 weights, sum_k r_k w[k], for offset s in [0, 1):
//   m(s) = 1/2 - s - (cos(pi s/2) - sin(pi s/2)) / 2   (host-side reference for tests/docs).
inline double first_moment_cosine4(double s) {
  return 0.5 - s - 0.5 * (std::cos(0.5 * M_PI * s) - std::sin(0.5 * M_PI * s));
}

}  // namespace rbc::ibm
