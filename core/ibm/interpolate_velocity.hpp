#pragma once
// Velocity of one marker interpolated from the lattice (paper sec. II.B, after eq. delta_f):
//   v(X) = sum over the 64 stencil nodes of D(x_n - X) u(x_n),
// summed in the fixed stencil order of marker_stencil.hpp. Stencil rows beyond a wall carry
// the ghost value u_ghost = 2 u_wall - u(mirror), u_wall = (0, 0, wall speed): the linear
// extrapolation through the wall, exact for a linear (Couette) profile, so the interpolated
// velocity on the wall plane is the wall velocity.
#include "core/ibm/marker_stencil.hpp"
#include "core/lbm/grid.hpp"
#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::ibm {

// u: velocity field SoA (u[a * nodes + n]). wall_top / wall_bottom: z-speeds of the walls at
// Y = ny and Y = 0 during this step.
RBC_HD_INLINE Vec3 interpolate_velocity(const double* u, const Grid& g, double wall_top,
                                        double wall_bottom, Vec3 X) {
  const std::size_t N = g.nodes();
  const MarkerStencil st = marker_stencil(X);
  // The rows of each axis once (stencil_node's wrap, mirror and ghost side), then the 64
  // entries in ascending k = kx + 4 (ky + 4 kz) with stencil_node's D = (wx wy) wz.
  int ix[4], iy[4], iz[4], side[4];
  for (int j = 0; j < 4; ++j) {
    ix[j] = wrap_periodic(st.x.first + j, g.nx);
    iy[j] = mirror_row(st.y.first + j, g.ny);
    side[j] = ghost_side(st.y.first + j, g.ny);
    iz[j] = wrap_periodic(st.z.first + j, g.nz);
  }
  Vec3 v{0, 0, 0};
  for (int kz = 0; kz < 4; ++kz)
    for (int ky = 0; ky < 4; ++ky) {
      for (int kx = 0; kx < 4; ++kx) {
        const std::size_t n = g.index(ix[kx], iy[ky], iz[kz]);
        const double D = (st.x.w[kx] * st.y.w[ky]) * st.z.w[kz];
        double ux = u[n], uy = u[N + n], uz = u[2 * N + n];
        if (side[ky] != 0) {  // ghost: 2 u_wall - u(mirror)
          const double uw = side[ky] > 0 ? wall_top : wall_bottom;
          ux = -ux;
          uy = -uy;
          uz = 2.0 * uw - uz;
        }
        v.x += D * ux;
        v.y += D * uy;
        v.z += D * uz;
      }
    }
  return v;
}

// The interpolated field as a callable (for the node update, node_update.hpp).
struct LatticeVelocity {
  const double* u;
  Grid g;
  double wall_top, wall_bottom;
  RBC_HD_INLINE Vec3 operator()(Vec3 X) const {
    return interpolate_velocity(u, g, wall_top, wall_bottom, X);
  }
};

}  // namespace rbc::ibm
