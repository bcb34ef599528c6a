#pragma once
// Velocity of one marker interpolated from the lattice (paper sec. II.B, after eq. delta_f):
//   v(X) = sum over the 64 stencil nodes of D(x_n - X) u(x_n),
// summed in the fixed stencil order of marker_stencil.hpp. Stencil rows beyond a wall carry
// the ghost value u_ghost = 2 u_wall - u(mirror), u_wall = (0, 0, wall speed): the linear
// extrapolation through the wall, exact for a linear (Couette) profile, so the interpolated
// velocity on the wall plane is the wall velocity.
#include <vector>

#include "core/ibm/marker_stencil.hpp"
#include "core/lbm/grid.hpp"
#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::ibm {

// The velocity at fluid node (x, y, z): from the SoA field u[a * nodes + n] (the reference's
// layout) or the packed field u[n] = (ux, uy, uz) (the GPU's: one 24-byte read per entry).
struct FieldVelocity {
  const double* u;
  Grid g;
  RBC_HD_INLINE Vec3 operator()(int x, int y, int z) const {
    const std::size_t N = g.nodes(), n = g.index(x, y, z);
    return {u[n], u[N + n], u[2 * N + n]};
  }
};
struct PackedVelocity {
  const Vec3* u;
  Grid g;
  RBC_HD_INLINE Vec3 operator()(int x, int y, int z) const { return u[g.index(x, y, z)]; }
};

// The SoA field (3 * nodes) in the packed layout (host; the GPU's host wrappers and tests).
inline std::vector<Vec3> packed_velocity(const std::vector<double>& u) {
  const std::size_t N = u.size() / 3;
  std::vector<Vec3> p(N);
  for (std::size_t n = 0; n < N; ++n) p[n] = Vec3{u[n], u[N + n], u[2 * N + n]};
  return p;
}

// u_at(x, y, z): a node's velocity (the same doubles in either layout, so the same sum).
// wall_top / wall_bottom: z-speeds of the walls at Y = ny and Y = 0 during this step.
// kernel: the scene's cells.delta_kernel (core/ibm/delta_kernel.hpp).
template <class NodeVelocity>
RBC_HD_INLINE Vec3 interpolate_velocity_at(const NodeVelocity& u_at, const Grid& g, double wall_top,
                                           double wall_bottom, Vec3 X, DeltaKernel kernel = DeltaKernel::cosine4) {
  const MarkerStencil st = marker_stencil(X, kernel);
  const StencilRows r = stencil_rows(st, g);  // entries in ascending k, as stencil_node
  Vec3 v{0, 0, 0};
  RBC_UNROLL
  for (int kz = 0; kz < 4; ++kz)
    RBC_UNROLL
    for (int ky = 0; ky < 4; ++ky) {
      RBC_UNROLL
      for (int kx = 0; kx < 4; ++kx) {
        const double D = stencil_weight(st.x.w[kx], st.y.w[ky], st.z.w[kz]);
        const Vec3 un = u_at(r.x[kx], r.y[ky], r.z[kz]);
        double ux = un.x, uy = un.y, uz = un.z;
        if (r.side[ky] != 0) {  // ghost: 2 u_wall - u(mirror)
          const double uw = r.side[ky] > 0 ? wall_top : wall_bottom;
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

// u: SoA field (u[a * nodes + n]) or packed field (u[n]).
RBC_HD_INLINE Vec3 interpolate_velocity(const double* u, const Grid& g, double wall_top, double wall_bottom,
                                        Vec3 X, DeltaKernel kernel = DeltaKernel::cosine4) {
  return interpolate_velocity_at(FieldVelocity{u, g}, g, wall_top, wall_bottom, X, kernel);
}
RBC_HD_INLINE Vec3 interpolate_velocity(const Vec3* u, const Grid& g, double wall_top, double wall_bottom, Vec3 X,
                                        DeltaKernel kernel = DeltaKernel::cosine4) {
  return interpolate_velocity_at(PackedVelocity{u, g}, g, wall_top, wall_bottom, X, kernel);
}

// The interpolated field as a callable (for the node update, node_update.hpp); U = double (SoA)
// or Vec3 (packed).
template <class U>
struct LatticeVelocityOf {
  const U* u;
  Grid g;
  double wall_top, wall_bottom;
  DeltaKernel kernel = DeltaKernel::cosine4;
  RBC_HD_INLINE Vec3 operator()(Vec3 X) const { return interpolate_velocity(u, g, wall_top, wall_bottom, X, kernel); }
};
using LatticeVelocity = LatticeVelocityOf<double>;

// The same callable over any node accessor: a backend's own reader of the same doubles (the GPU's
// paired loads, gpu/ibm_kernels.cuh) gives the same sum.
template <class NodeVelocity>
struct LatticeVelocityAt {
  NodeVelocity u_at;
  Grid g;
  double wall_top, wall_bottom;
  DeltaKernel kernel = DeltaKernel::cosine4;
  RBC_HD_INLINE Vec3 operator()(Vec3 X) const {
    return interpolate_velocity_at(u_at, g, wall_top, wall_bottom, X, kernel);
  }
};

}  // namespace rbc::ibm
