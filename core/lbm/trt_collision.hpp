#pragma once
// Two-relaxation-time (TRT) collision of one node with Guo forcing (Ginzburg, Verhaeghe &
// d'Humieres 2008, Commun. Comput. Phys. 3, 427; forcing in the TRT form of Seta 2013,
// Phys. Rev. E 87, 063304). With f_i^+- = (f_i +- f_opp(i))/2 and the same split of f^eq and S:
//   f_i* = f_i - (f_i^+ - f_i^eq+)/tau+ - (f_i^- - f_i^eq-)/tau-
//              + (1 - 1/(2 tau+)) S_i^+ + (1 - 1/(2 tau-)) S_i^-
// tau+ sets the viscosity, nu = (tau+ - 1/2)/3, as tau does in BGK. tau- follows from the
// "magic" parameter Lambda = (tau+ - 1/2)(tau- - 1/2), held fixed when tau+ varies from node
// to node (viscosity contrast). Lambda = 3/16 puts a bounce-back wall half-way between nodes
// at every tau+ (d'Humieres & Ginzburg 2009, Comput. Math. Appl. 58, 823); Lambda = (tau - 1/2)^2
// gives tau- = tau+, which is BGK. The moments are BGK's: rho u = sum c_i f_i + F/2, and the
// stored f* give rho u = sum c_i f*_i - F/2 (moments_post_collision), since the odd
// relaxation and source add F/(2 tau-) + F - F/(2 tau-) = F to the momentum.
#include "core/lbm/bgk_collision.hpp"
#include "core/lbm/d3q19.hpp"
#include "core/lbm/equilibrium.hpp"
#include "core/lbm/guo_forcing.hpp"

namespace rbc::lbm {

// tau- = 1/2 + Lambda / (tau+ - 1/2).
template <class T>
RBC_HD_INLINE T trt_tau_minus(T tau_plus, double Lambda) {
  return 0.5 + Lambda / (tau_plus - 0.5);
}

// Collide in place; kForce = false drops the source (then F must be zero). Directions in
// opposite pairs (i, i+1), i = 1, 3, ..., 17, as collide_bgk.
template <bool kForce, class T>
RBC_HD_INLINE NodeMoments<T> collide_trt(T f[d3q19::Q], T tau_plus, double Lambda, T Fx, T Fy, T Fz) {
  using namespace d3q19;
  const NodeMoments<T> m = moments(f, Fx, Fy, Fz);
  const T omega_p = 1.0 / tau_plus;
  const T omega_m = 1.0 / trt_tau_minus(tau_plus, Lambda);
  const T uu = m.ux * m.ux + m.uy * m.uy + m.uz * m.uz;
  const T k_p = 1.0 - 0.5 * omega_p, k_m = 1.0 - 0.5 * omega_m;  // Guo prefactors of S^+, S^-
  const T uF = m.ux * Fx + m.uy * Fy + m.uz * Fz;
  {  // rest population: even only
    const EvenOdd<T> e = equilibrium_even_odd(0, m.rho, m.ux, m.uy, m.uz, uu);
    f[0] = f[0] - omega_p * (f[0] - e.even);
    if (kForce) f[0] += k_p * guo_source_parts(0, m.ux, m.uy, m.uz, Fx, Fy, Fz, uF).even;
  }
  RBC_UNROLL
  for (int i = 1; i < Q; i += 2) {
    const EvenOdd<T> e = equilibrium_even_odd(i, m.rho, m.ux, m.uy, m.uz, uu);
    const T d_p = omega_p * (0.5 * (f[i] + f[i + 1]) - e.even);
    const T d_m = omega_m * (0.5 * (f[i] - f[i + 1]) - e.odd);
    T fi = f[i] - d_p - d_m;
    T fo = f[i + 1] - d_p + d_m;
    if (kForce) {
      const EvenOdd<T> s = guo_source_parts(i, m.ux, m.uy, m.uz, Fx, Fy, Fz, uF);
      const T s_p = k_p * s.even, s_m = k_m * s.odd;
      fi += s_p + s_m;
      fo += s_p - s_m;
    }
    f[i] = fi;
    f[i + 1] = fo;
  }
  return m;
}

}  // namespace rbc::lbm
