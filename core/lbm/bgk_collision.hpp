#pragma once
// BGK collision of one node with Guo forcing (paper eq. LB):
//   f_i* = f_i - (f_i - f_i^eq)/tau + S_i
// Moments (Guo 2002, eq. 19): rho = sum f_i,  rho u = sum c_i f_i + F/2.
// Summation order is fixed (i = 0..18) so host and device round identically. T is double
// (reference, GPU) or a pack of nodes (the fast CPU row loop, cpu/simd_pack.hpp).
#include "core/lbm/d3q19.hpp"
#include "core/lbm/equilibrium.hpp"
#include "core/lbm/guo_forcing.hpp"
#include "core/real_literal.hpp"

namespace rbc::lbm {

template <class T>
struct NodeMoments {
  T rho, ux, uy, uz;
};

// The zeroth and first moments of populations f, sum f_i and sum c_i f_i.
template <class T>
struct DensityMomentum {
  T rho, jx, jy, jz;
};
template <class T>
RBC_HD_INLINE DensityMomentum<T> density_momentum(const T f[d3q19::Q]) {
  using namespace d3q19;
  // Sums over the directions with c_ia != 0 only (faces then edges, ascending i).
  T rho = f[0];
  RBC_UNROLL
  for (int i = 1; i < Q; ++i) rho += f[i];
  T j[3] = {T{}, T{}, T{}};
  RBC_UNROLL
  for (int a = 0; a < 3; ++a) {
    bool first = true;
    RBC_UNROLL
    for (int i = 1; i < Q; ++i) {
      if (c(i, a) == 0) continue;
      const T t = c(i, a) > 0 ? f[i] : -f[i];
      if (first)
        j[a] = t;
      else
        j[a] = j[a] + t;
      first = false;
    }
  }
  return {rho, j[0], j[1], j[2]};
}

// Density and (force-shifted) velocity of pre-collision populations f.
template <class T>
RBC_HD_INLINE NodeMoments<T> moments(const T f[d3q19::Q], T Fx, T Fy, T Fz) {
  const DensityMomentum<T> s = density_momentum(f);
  const T inv_rho = lit<T>(1.0) / s.rho;
  const auto h = lit<T>(0.5);
  return {s.rho, (s.jx + h * Fx) * inv_rho, (s.jy + h * Fy) * inv_rho, (s.jz + h * Fz) * inv_rho};
}

// The BGK relaxation with the Guo source, in place, given the even and odd parts of the
// equilibrium by eq(i) (equilibrium_even_odd here; its shifted form in core/lbm/bgk_shifted.hpp):
//   f_i <- f_i - omega (f_i - f_i^eq) + S_i.
// Directions are taken in opposite pairs (i, i+1), i = 1, 3, ..., 17, sharing the even part of
// f^eq and S. kForce = false drops the Guo terms; then the force arguments must be zero.
template <bool kForce, class T, class Eq>
RBC_HD_INLINE void relax_bgk(T f[d3q19::Q], const Eq& eq, T omega, T k, T ux, T uy, T uz, T Fx, T Fy, T Fz, T uF) {
  using namespace d3q19;
  {  // rest population: c_0 = 0, no odd part
    const EvenOdd<T> e = eq(0);
    f[0] = f[0] - omega * (f[0] - e.even);
    if (kForce) f[0] += guo_source_even_odd(0, k, ux, uy, uz, Fx, Fy, Fz, uF).even;
  }
  RBC_UNROLL
  for (int i = 1; i < Q; i += 2) {
    const EvenOdd<T> e = eq(i);
    T fi = f[i] - omega * (f[i] - (e.even + e.odd));
    T fo = f[i + 1] - omega * (f[i + 1] - (e.even - e.odd));
    if (kForce) {
      const EvenOdd<T> s = guo_source_even_odd(i, k, ux, uy, uz, Fx, Fy, Fz, uF);
      fi += s.even + s.odd;
      fo += s.even - s.odd;
    }
    f[i] = fi;
    f[i + 1] = fo;
  }
}

// f^eq of direction i at the node's moments (Krüger et al. 2017, eq. 3.54), for relax_bgk.
template <class T>
struct Equilibrium {
  T rho, ux, uy, uz, uu;
  RBC_HD_INLINE EvenOdd<T> operator()(int i) const { return equilibrium_even_odd(i, rho, ux, uy, uz, uu); }
};

// Collide in place (relax_bgk with the equilibrium of the node's moments).
template <bool kForce, class T>
RBC_HD_INLINE NodeMoments<T> collide_bgk(T f[d3q19::Q], T tau, T Fx, T Fy, T Fz) {
  const NodeMoments<T> m = moments(f, Fx, Fy, Fz);
  const T omega = lit<T>(1.0) / tau;
  const T uu = m.ux * m.ux + m.uy * m.uy + m.uz * m.uz;
  const T k = lit<T>(1.0) - lit<T>(0.5) / tau;  // Guo prefactor
  const T uF = m.ux * Fx + m.uy * Fy + m.uz * Fz;
  relax_bgk<kForce>(f, Equilibrium<T>{m.rho, m.ux, m.uy, m.uz, uu}, omega, k, m.ux, m.uy, m.uz, Fx, Fy, Fz, uF);
  return m;
}

// Physical moments from stored post-collision populations f*:
//   rho = sum f*_i,  rho u = sum c_i f*_i - F/2   (the Guo source adds F - F/(2 tau) to
//   the momentum and the BGK relaxation adds F/(2 tau)).
template <class T>
RBC_HD_INLINE NodeMoments<T> moments_post_collision(const T f[d3q19::Q], T Fx, T Fy, T Fz) {
  return moments(f, -Fx, -Fy, -Fz);
}

}  // namespace rbc::lbm
