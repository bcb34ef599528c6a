#pragma once
// The 64 lattice nodes of one marker's delta stencil and their weights D = phi phi phi
// (eq. delta_f; phi of the scene's kernel, core/ibm/delta_kernel.hpp), in the fixed order k = kx + 4 (ky + 4 kz), kx fastest. Both interpolation
// and spreading walk this order, on both backends.
//
// Boundaries (docs/method/03-immersed-boundary.md, "wall treatment"):
//  - x and z are periodic: stencil column i maps to node i mod n. Marker positions are stored
//    unwrapped (membranes are never cut by a periodic seam); wrapping happens only here.
//  - y is wall-bounded, walls at Y = 0 and Y = ny (half a node beyond rows 0 and ny-1). A
//    stencil row beyond a wall is a ghost row; its mirror row inside the fluid is
//    -1 - y (bottom) or 2 ny - 1 - y (top). Interpolation uses the ghost value
//    2 u_wall - u(mirror) (interpolate_velocity.hpp); spreading is its transpose
//    (spreading_stencil, wall_share below), or the older mirror rule. Valid (single reflection) for rows in [-ny, 2 ny); the reference rejects
//    markers with |Y - ny/2| > ny/2 + 1, and the final clamp only keeps a device kernel
//    in bounds should such a marker reach it.
#include <cstddef>

#include "core/ibm/delta_kernel.hpp"
#include "core/lbm/grid.hpp"
#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::ibm {

constexpr int kStencilNodes = 64;

RBC_HD_INLINE int wrap_periodic(int i, int n) {
  const int r = i % n;
  return r < 0 ? r + n : r;
}

// Which side a stencil row lies on: 0 fluid, -1 beyond the bottom wall, +1 beyond the top.
RBC_HD_INLINE int ghost_side(int y, int ny) { return y < 0 ? -1 : (y >= ny ? 1 : 0); }

// The fluid row standing for stencil row y (itself inside the fluid, else its mirror).
RBC_HD_INLINE int mirror_row(int y, int ny) {
  int m = y < 0 ? -1 - y : (y >= ny ? 2 * ny - 1 - y : y);
  m = m < 0 ? 0 : (m >= ny ? ny - 1 : m);  // memory-safety clamp (see header comment)
  return m;
}

// Weight of stencil entry (kx, ky, kz): D = (phi_x phi_y) phi_z, in this association everywhere.
RBC_HD_INLINE double stencil_weight(double wx, double wy, double wz) { return (wx * wy) * wz; }

struct MarkerStencil {
  Stencil1D x, y, z;
};

// kernel: the scene's cells.delta_kernel; the default is the paper's (decision 28).
RBC_HD_INLINE MarkerStencil marker_stencil(Vec3 X, DeltaKernel kernel = DeltaKernel::cosine4) {
  return {stencil_1d(X.x, kernel), stencil_1d(X.y, kernel), stencil_1d(X.z, kernel)};
}

// How spreading treats a ghost row (scene key cells.wall_spreading, docs/method/03-immersed-boundary.md):
//  adjoint: the transpose of interpolation. Interpolation reads a ghost as 2 u_wall - u(mirror):
//           -D on the mirror node and 2 D on the wall. Spreading therefore adds -D F to the mirror
//           node and gives 2 D F to the wall (wall_share), so that sum_m F_m.v_m = sum_n f_n.u_n +
//           F_wall.u_wall exactly, and fluid plus walls receive the force and torque of the
//           free-space kernel.
//  mirror:  the ghost's +D F is added to the mirror node (the fluid keeps all of F; the torque is
//           off by up to 0.65 |F|).
enum class WallSpreading { adjoint, mirror };

// The stencil spreading uses: marker_stencil's, with the y weights of ghost rows negated under
// the adjoint rule (an exact sign flip: D = (wx wy) wz changes sign and nothing else).
RBC_HD_INLINE MarkerStencil spreading_stencil(Vec3 X, int ny, WallSpreading rule,
                                              DeltaKernel kernel = DeltaKernel::cosine4) {
  MarkerStencil st = marker_stencil(X, kernel);
  if (rule == WallSpreading::adjoint)
    for (int j = 0; j < 4; ++j)
      if (ghost_side(st.y.first + j, ny) != 0) st.y.w[j] = -st.y.w[j];
  return st;
}

// The shares of a marker's force the walls take under the adjoint rule: 2 sum of the ghost rows'
// y weights beyond each wall (x and z weights sum to 1). Zero for markers 2 or more spacings
// from both walls, and under the mirror rule.
struct WallShare {
  double top = 0, bottom = 0;
};
RBC_HD_INLINE WallShare wall_share(Vec3 X, int ny, WallSpreading rule, DeltaKernel kernel = DeltaKernel::cosine4) {
  WallShare w;
  if (rule != WallSpreading::adjoint) return w;
  const Stencil1D sy = stencil_1d(X.y, kernel);
  for (int j = 0; j < 4; ++j) {
    const int side = ghost_side(sy.first + j, ny);
    if (side > 0) w.top += 2.0 * sy.w[j];
    if (side < 0) w.bottom += 2.0 * sy.w[j];
  }
  return w;
}

// Stencil entry k: the fluid node it reads/writes, its weight D, and its ghost side.
struct StencilNode {
  std::size_t node;
  double D;
  int side;  // ghost_side of the stencil row (0: an ordinary fluid node)
};

// The stencil's rows along each axis once (the wrap, mirror and ghost side of stencil_node), for
// loops over all 64 entries: entry k = kx + 4 (ky + 4 kz) is node g.index(x[kx], y[ky], z[kz])
// with D = (st.x.w[kx] st.y.w[ky]) st.z.w[kz], exactly stencil_node(st, g, k).
struct StencilRows {
  int x[4], y[4], z[4], side[4];  // side: ghost_side of row y
};

RBC_HD_INLINE StencilRows stencil_rows(const MarkerStencil& st, const Grid& g) {
  StencilRows r;
  for (int j = 0; j < 4; ++j) {
    r.x[j] = wrap_periodic(st.x.first + j, g.nx);
    r.y[j] = mirror_row(st.y.first + j, g.ny);
    r.side[j] = ghost_side(st.y.first + j, g.ny);
    r.z[j] = wrap_periodic(st.z.first + j, g.nz);
  }
  return r;
}

RBC_HD_INLINE StencilNode stencil_node(const MarkerStencil& st, const Grid& g, int k) {
  const int kx = k & 3, ky = (k >> 2) & 3, kz = k >> 4;
  const int y = st.y.first + ky;
  StencilNode e;
  e.node = g.index(wrap_periodic(st.x.first + kx, g.nx), mirror_row(y, g.ny),
                   wrap_periodic(st.z.first + kz, g.nz));
  e.D = stencil_weight(st.x.w[kx], st.y.w[ky], st.z.w[kz]);
  e.side = ghost_side(y, g.ny);
  return e;
}

}  // namespace rbc::ibm
