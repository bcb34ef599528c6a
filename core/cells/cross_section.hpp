#pragma once
// Area of the cross-section of a closed membrane with the plane y = c, exact for the triangulated
// surface (the effective volume fraction profile phi_y of the paper's appendix A, Fig. A1(b)).
// Divergence theorem on the part V_c = V ∩ {y < c} with the field e_y:
//   0 = ∮_{∂V_c} n_y dS = ∫_{S ∩ {y<c}} n_y dS + A(c)   =>   A(c) = -Σ_T (n_y dS)(T ∩ {y<c}),
// and the y-component of a planar polygon's vector area is (1/2) Σ_i (z_i x_{i+1} - x_i z_{i+1}).
// Each triangle is clipped to y < c on its own (Sutherland-Hodgman against one plane); a vertex
// with y == c counts as above, so every edge is cut at most once. An edge shared by two triangles
// is cut from its lower to its upper end in both, so the two see the same point bit for bit.
// The vector area of an open surface depends only on its boundary curve, so A is unchanged by a
// shift in x and z (unwrapped periodic positions): callers subtract a reference point first to
// keep the products small.
#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::cells {

// Point where the edge from p (y < c) to q (y >= c) meets y = c.
RBC_HD_INLINE Vec3 cut_point(Vec3 p, Vec3 q, double c) {
  const double t = (c - p.y) / (q.y - p.y);
  return {p.x + t * (q.x - p.x), c, p.z + t * (q.z - p.z)};
}

// (n_y dS) of triangle (a, b, c0) clipped to y < c: (1/2) Σ (z_i x_{i+1} - x_i z_{i+1}).
RBC_HD_INLINE double clipped_projected_area(Vec3 a, Vec3 b, Vec3 c0, double c) {
  const Vec3 v[3] = {a, b, c0};
  Vec3 poly[4];
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const Vec3 p = v[i], q = v[(i + 1) % 3];
    const bool p_below = p.y < c, q_below = q.y < c;
    if (p_below) poly[n++] = p;
    if (p_below != q_below) poly[n++] = p_below ? cut_point(p, q, c) : cut_point(q, p, c);
  }
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec3 p = poly[i], q = poly[(i + 1) % n];
    s += p.z * q.x - p.x * q.z;
  }
  return 0.5 * s;
}

}  // namespace rbc::cells
