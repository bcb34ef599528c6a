#pragma once
// BGK with Guo forcing (core/lbm/bgk_collision.hpp, paper eq. LB) on the shifted populations
// g_i = f_i - w_i that FP32 storage keeps (core/lbm/population_storage.hpp; "DDF shifting",
// Lehmann et al. 2022, PRE 106, 015308, sec. II B). With rho = 1 + drho and sum_i c_i w_i = 0:
//   drho = sum g_i,   rho u = sum c_i g_i + F/2,
//   g_i* = g_i - (g_i - g_i^eq)/tau + S_i,
//   g_i^eq = f_i^eq - w_i = w_i [drho + rho (3 c_i.u + 9/2 (c_i.u)^2 - 3/2 u.u)].
// The same operator as collide_bgk, rearranged so that no term of the size of w_i is formed
// and subtracted again: in FP32 arithmetic (T = float) every operand is of the deviation's size
// (about 1e-3 w_i in a sheared suspension), so it keeps the digits FP32 storage keeps. The GPU's
// FP32-arithmetic step calls it (gpu/lbm_kernels.cuh, kFp32Arith; docs/gpu-performance.md "Performance");
// verification/lbm/test_bgk_shifted.cpp checks it against collide_bgk.
#include "core/lbm/bgk_collision.hpp"
#include "core/real_literal.hpp"

namespace rbc::lbm {

template <class T>
struct ShiftedMoments {
  T drho, ux, uy, uz;
};

// drho and the (force-shifted) velocity of shifted pre-collision populations g.
template <class T>
RBC_HD_INLINE ShiftedMoments<T> moments_shifted(const T g[d3q19::Q], T Fx, T Fy, T Fz) {
  const DensityMomentum<T> s = density_momentum(g);  // sum g_i = drho, sum c_i g_i = rho u - F/2
  const T inv_rho = lit<T>(1.0) / (lit<T>(1.0) + s.rho);
  const T h = lit<T>(0.5);
  return {s.rho, (s.jx + h * Fx) * inv_rho, (s.jy + h * Fy) * inv_rho, (s.jz + h * Fz) * inv_rho};
}

// g_i^eq in parts even and odd in c_i (as equilibrium_even_odd): g_i^eq = even + odd,
// g_opp(i)^eq = even - odd, even = w_i [drho + rho (9/2 (c_i.u)^2 - 3/2 u.u)], odd = 3 w_i rho c_i.u.
template <class T>
RBC_HD_INLINE EvenOdd<T> equilibrium_even_odd_shifted(int i, T drho, T rho, T ux, T uy, T uz, T uu) {
  const T cu = d3q19::c_dot(i, ux, uy, uz);
  const T wi = lit<T>(d3q19::w(i));
  return {wi * (drho + rho * (lit<T>(4.5) * cu * cu - lit<T>(1.5) * uu)), wi * rho * (lit<T>(3.0) * cu)};
}

// g_i^eq of direction i at the node's moments, for relax_bgk (core/lbm/bgk_collision.hpp).
template <class T>
struct ShiftedEquilibrium {
  T drho, rho, ux, uy, uz, uu;
  RBC_HD_INLINE EvenOdd<T> operator()(int i) const {
    return equilibrium_even_odd_shifted(i, drho, rho, ux, uy, uz, uu);
  }
};

// Collide in place (kForce as collide_bgk): the same relaxation, on g with g^eq.
template <bool kForce, class T>
RBC_HD_INLINE ShiftedMoments<T> collide_bgk_shifted(T g[d3q19::Q], T tau, T Fx, T Fy, T Fz) {
  const ShiftedMoments<T> m = moments_shifted(g, Fx, Fy, Fz);
  const T rho = lit<T>(1.0) + m.drho;
  const T omega = lit<T>(1.0) / tau;
  const T uu = m.ux * m.ux + m.uy * m.uy + m.uz * m.uz;
  const T k = lit<T>(1.0) - lit<T>(0.5) / tau;  // Guo prefactor
  const T uF = m.ux * Fx + m.uy * Fy + m.uz * Fz;
  relax_bgk<kForce>(g, ShiftedEquilibrium<T>{m.drho, rho, m.ux, m.uy, m.uz, uu}, omega, k, m.ux, m.uy, m.uz, Fx, Fy,
                    Fz, uF);
  return m;
}

// Physical moments from shifted post-collision populations (as moments_post_collision).
template <class T>
RBC_HD_INLINE ShiftedMoments<T> moments_post_collision_shifted(const T g[d3q19::Q], T Fx, T Fy, T Fz) {
  return moments_shifted(g, -Fx, -Fy, -Fz);
}

}  // namespace rbc::lbm
