#pragma once
// Second-order equilibrium (Krüger et al. 2017, eq. 3.54):
//   f_i^eq = w_i rho [1 + (c_i.u)/cs^2 + (c_i.u)^2/(2 cs^4) - u.u/(2 cs^2)],  cs^2 = 1/3.
// T is double, or a pack of nodes (cpu/simd_pack.hpp) evaluated lane by lane with
// the same operations in the same order, hence the same bits.
#include "core/lbm/d3q19.hpp"
#include "core/real_literal.hpp"

namespace rbc::lbm {

template <class T>
RBC_HD_INLINE T equilibrium(int i, T rho, T ux, T uy, T uz) {
  using namespace d3q19;
  const T cu = c(i, 0) * ux + c(i, 1) * uy + c(i, 2) * uz;
  const T uu = ux * ux + uy * uy + uz * uz;
  return w(i) * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * uu);
}

}  // namespace rbc::lbm

namespace rbc::lbm {

// The same equilibrium split into its parts even and odd in c_i, for a direction i and its
// opposite: f_i^eq = even + odd, f_opp(i)^eq = even - odd, with
//   even = w_i rho [1 + 9/2 (c_i.u)^2 - 3/2 u.u],   odd = 3 w_i rho (c_i.u).
// The collision uses this form: half the work of evaluating the 19 equilibria one by one.
template <class T>
struct EvenOdd {
  T even, odd;
};
template <class T>
RBC_HD_INLINE EvenOdd<T> equilibrium_even_odd(int i, T rho, T ux, T uy, T uz, T uu) {
  using namespace d3q19;
  const T cu = c_dot(i, ux, uy, uz);
  const T wr = lit<T>(w(i)) * rho;  // lit: float constants for float arithmetic, else unchanged
  return {wr * (lit<T>(1.0) + lit<T>(4.5) * cu * cu - lit<T>(1.5) * uu), wr * (lit<T>(3.0) * cu)};
}

}  // namespace rbc::lbm
