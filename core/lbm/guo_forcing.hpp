#pragma once
// Guo, Zheng & Shi (2002) forcing, Phys. Rev. E 65, 046308, eq. (20):
//   S_i = (1 - 1/(2 tau)) w_i [ (c_i - u)/cs^2 + (c_i.u) c_i / cs^4 ] . F
// with the velocity shifted by half the force, rho u = sum_i c_i f_i + F/2 (eq. 19).
#include "core/lbm/d3q19.hpp"
#include "core/lbm/equilibrium.hpp"
#include "core/real_literal.hpp"

namespace rbc::lbm {

template <class T>
RBC_HD_INLINE T guo_source(int i, T tau, T ux, T uy, T uz, T Fx, T Fy, T Fz) {
  using namespace d3q19;
  const int cx = c(i, 0), cy = c(i, 1), cz = c(i, 2);
  const T cu = cx * ux + cy * uy + cz * uz;
  const T term = 3.0 * ((cx - ux) * Fx + (cy - uy) * Fy + (cz - uz) * Fz) + 9.0 * cu * (cx * Fx + cy * Fy + cz * Fz);
  return (1.0 - 0.5 / tau) * w(i) * term;
}

}  // namespace rbc::lbm

namespace rbc::lbm {

// Guo source split into parts even and odd in c_i: S_i = even + odd, S_opp(i) = even - odd,
//   even = (1 - 1/(2 tau)) w_i [9 (c_i.u)(c_i.F) - 3 u.F],   odd = (1 - 1/(2 tau)) w_i 3 (c_i.F).
template <class T>
RBC_HD_INLINE EvenOdd<T> guo_source_even_odd(int i, T k, T ux, T uy, T uz, T Fx, T Fy, T Fz, T uF) {
  using namespace d3q19;
  const T cu = c_dot(i, ux, uy, uz);
  const T cF = c_dot(i, Fx, Fy, Fz);
  const T kw = k * lit<T>(w(i));  // lit: float constants for float arithmetic, else unchanged
  return {kw * (lit<T>(9.0) * cu * cF - lit<T>(3.0) * uF), kw * (lit<T>(3.0) * cF)};
}

}  // namespace rbc::lbm

namespace rbc::lbm {

// The same parts without the prefactor, for TRT, which weighs them with (1 - 1/(2 tau+)) and
// (1 - 1/(2 tau-)):  even = w_i [9 (c_i.u)(c_i.F) - 3 u.F],  odd = w_i 3 (c_i.F).
template <class T>
RBC_HD_INLINE EvenOdd<T> guo_source_parts(int i, T ux, T uy, T uz, T Fx, T Fy, T Fz, T uF) {
  using namespace d3q19;
  const T cu = c_dot(i, ux, uy, uz);
  const T cF = c_dot(i, Fx, Fy, Fz);
  return {w(i) * (9.0 * cu * cF - 3.0 * uF), w(i) * (3.0 * cF)};
}

}  // namespace rbc::lbm
