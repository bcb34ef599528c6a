#pragma once
// Test helpers shared by the delta-kernel and wall-rule suites: a 1-D stencil's moment sums, and
// the net force and torque that fluid plus walls receive from a spreading.
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/ibm/delta_kernel.hpp"
#include "core/ibm/wall_force.hpp"
#include "core/lbm/grid.hpp"
#include "core/vec3.hpp"

namespace rbc::test {

// sum w, the sum over even nodes, sum w^2 and the first moment sum r_k w_k (r_k = x_k - X).
struct StencilSums {
  double s0 = 0, even = 0, s2 = 0, s1 = 0;
};
inline StencilSums stencil_sums(const ibm::Stencil1D& st, double X) {
  StencilSums m;
  for (int k = 0; k < 4; ++k) {
    const double r = (st.first + k + 0.5) - X;
    m.s0 += st.w[k];
    m.s2 += st.w[k] * st.w[k];
    m.s1 += r * st.w[k];
    if (((st.first + k) & 1) == 0) m.even += st.w[k];
  }
  return m;
}

// The largest component of the net force and of the net torque about c of the spread field f
// (SoA, node n at (x, y, z) + 0.5) and of each marker's wall shares (acting at (X.x, wall, X.z):
// its x and z weights have centroid X exactly), summed in long double. No stencil may cross the
// periodic seam (node positions are not unwrapped).
struct NetLoad {
  double force = 0, torque = 0;
};
inline NetLoad net_force_and_torque(const Grid& g, const std::vector<double>& f, const std::vector<Vec3>& X,
                                    const std::vector<Vec3>& F, ibm::WallSpreading rule, ibm::DeltaKernel kernel,
                                    Vec3 c) {
  const std::size_t N = g.nodes();
  long double Ft[3] = {0, 0, 0}, Tt[3] = {0, 0, 0};
  auto add = [&](Vec3 r, Vec3 q) {
    Ft[0] += q.x, Ft[1] += q.y, Ft[2] += q.z;
    const Vec3 t = cross(r, q);
    Tt[0] += t.x, Tt[1] += t.y, Tt[2] += t.z;
  };
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const std::size_t n = g.index(x, y, z);
        add(Vec3{x + 0.5, y + 0.5, z + 0.5} - c, Vec3{f[n], f[N + n], f[2 * N + n]});
      }
  for (std::size_t m = 0; m < X.size(); ++m) {
    const ibm::MarkerWallForce w = ibm::marker_wall_force(X[m], F[m], g.ny, rule, kernel);
    add(Vec3{X[m].x, static_cast<double>(g.ny), X[m].z} - c, w.top);
    add(Vec3{X[m].x, 0.0, X[m].z} - c, w.bottom);
  }
  NetLoad l;
  for (int a = 0; a < 3; ++a) {
    l.force = std::fmax(l.force, std::fabs(static_cast<double>(Ft[a])));
    l.torque = std::fmax(l.torque, std::fabs(static_cast<double>(Tt[a])));
  }
  return l;
}

}  // namespace rbc::test
