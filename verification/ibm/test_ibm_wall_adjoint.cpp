// The adjoint wall rule (core/ibm/marker_stencil.hpp: WallSpreading, core/ibm/wall_force.hpp;
// docs/method/03-immersed-boundary.md, section 3.3). Interpolation reads a ghost row as
// 2 u_wall - u(mirror); spreading is its transpose: -D F to the mirror node and 2 D F to the wall.
//  1. Power: sum_m F_m.v_m = sum_n f_n.u_n + F_top.u_top + F_bottom.u_bottom for any field and
//     any markers (the definition of adjoint); the mirror rule breaks it within 2 spacings.
//  2. A marker set with zero net force and zero net torque, near both walls, gives fluid plus
//     walls zero net force and zero net torque; the mirror rule leaves a torque.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/ibm/marker_stencil.hpp"
#include "core/ibm/wall_force.hpp"
#include "reference/ibm_interpolation.hpp"
#include "reference/ibm_spreading.hpp"
#include "verification/ibm/ibm_test_util.hpp"
#include "verification/ibm/stencil_sums.hpp"

using namespace rbc;
using ibm::WallSpreading;

namespace {

// Random smooth-free field: any u will do for the identity (it is linear in u).
std::vector<double> random_field(const Grid& g, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> u(3 * g.nodes());
  for (double& v : u) v = 0.05 * U(rng);
  return u;
}

struct Power {
  double markers, fluid, walls;
};

Power powers(const Grid& g, const std::vector<Vec3>& X, const std::vector<Vec3>& F, const std::vector<double>& u,
             const WallSpeeds& w, WallSpreading rule) {
  std::vector<Vec3> v;
  reference::interpolate_velocities(u, g, w, X, v);
  std::vector<double> f;
  reference::spread_forces(g, X, F, f, rule);
  const WallExchange W = ibm::direct_wall_force(X, F, g.ny, rule);
  long double pm = 0, pf = 0;
  for (std::size_t m = 0; m < X.size(); ++m) pm += dot(F[m], v[m]);
  for (std::size_t i = 0; i < f.size(); ++i) pf += static_cast<long double>(f[i]) * u[i];
  return {static_cast<double>(pm), static_cast<double>(pf), W.top.z * w.top + W.bottom.z * w.bottom};
}

}  // namespace

TEST(IbmWallAdjoint, PowerOfTheMarkersEqualsPowerIntoFluidAndWalls) {
  const Grid g{12, 10, 11};
  const WallSpeeds w{0.03, -0.02};
  const auto u = random_field(g, 4);
  // 300 markers within 2 spacings of either wall (every one has ghost rows), random forces.
  auto X = test::random_markers(300, {0, -0.9, 0}, {12, 2, 11}, 5);
  const auto Xt = test::random_markers(300, {0, 8, 0}, {12, 10.9, 11}, 6);
  X.insert(X.end(), Xt.begin(), Xt.end());
  const auto F = test::random_markers(X.size(), {-1, -1, -1}, {1, 1, 1}, 7);
  double scale = 0;
  for (const Vec3& p : F) scale += norm(p) * 0.05 * std::sqrt(3.0);  // sum |F| |u|_max
  const Power a = powers(g, X, F, u, w, WallSpreading::adjoint);
  const Power m = powers(g, X, F, u, w, WallSpreading::mirror);
  const double err_adj = std::fabs(a.markers - a.fluid - a.walls);
  const double err_mir = std::fabs(m.markers - m.fluid - m.walls);
  std::printf("[ibm] power near walls: markers %.6e; adjoint fluid + walls differ by %.2e, mirror by %.2e (of %.2e)\n",
              a.markers, err_adj, err_mir, scale);
  // Round-off of 64 products per marker and the fixed-point quantization (2^-(e+1) per
  // contribution, e >= 40 here): far below 1e-12 of the power scale.
  EXPECT_LE(err_adj, 1e-12 * scale);
  EXPECT_GT(err_mir, 1e-4 * scale);  // the mirror rule is not the transpose of the interpolation
}

// Markers on moment-free positions (integer or half-integer coordinates: the cosine kernel's
// first moment m(s) vanishes there, section 3.1), so that the free-space kernel itself gives the
// torque X x F exactly; pairs with opposite forces along their separation: zero net force and
// torque. Fluid + walls must then receive zero force and zero torque. The walls' force of a
// marker acts at (X.x, wall, X.z) (its x and z weights have centroid X exactly).
TEST(IbmWallAdjoint, ZeroForceAndTorqueSetSpreadsZeroForceAndTorque) {
  const Grid g{12, 10, 12};
  const std::vector<Vec3> X = {{4.5, 0.5, 5.5}, {6.0, 1.0, 6.5},    // near the bottom wall
                               {3.0, 0.0, 3.0}, {4.5, 1.5, 2.0},    // one on the wall plane
                               {7.5, 9.5, 4.0}, {8.0, 8.5, 5.5}};   // near the top wall
  std::vector<Vec3> F;
  for (std::size_t p = 0; p < X.size(); p += 2) {
    const Vec3 d = X[p] - X[p + 1];
    F.push_back(0.3 * d);
    F.push_back(-0.3 * d);
  }
  const Vec3 c{6, 5, 6};  // torque about the box centre
  for (WallSpreading rule : {WallSpreading::adjoint, WallSpreading::mirror}) {
    std::vector<double> f;
    reference::spread_forces(g, X, F, f, rule);
    const test::NetLoad net = test::net_force_and_torque(g, f, X, F, rule, ibm::DeltaKernel::cosine4, c);
    const double fmax = net.force, tmax = net.torque;
    const bool adj = rule == WallSpreading::adjoint;
    std::printf("[ibm] zero-force, zero-torque set near the walls, %s rule: |net force| %.2e, |net torque| %.2e\n",
                adj ? "adjoint" : "mirror", fmax, tmax);
    // |F| <= 0.5, |r| <= 8: round-off and quantization are below 1e-13.
    EXPECT_LE(fmax, 1e-13);
    if (adj)
      EXPECT_LE(tmax, 1e-13);
    else
      EXPECT_GT(tmax, 1e-2);  // the mirror rule's ghost shift (up to 0.65 |F| per marker)
  }
}

// Away from the walls the two rules are the same spreading, bit for bit, and the walls get nothing.
TEST(IbmWallAdjoint, RulesAgreeAwayFromTheWalls) {
  const Grid g{12, 10, 11};
  const auto X = test::random_markers(200, {-5, 2, -5}, {17, 8, 16}, 8);
  const auto F = test::random_markers(200, {-1, -1, -1}, {1, 1, 1}, 9);
  std::vector<double> a, b;
  reference::spread_forces(g, X, F, a, WallSpreading::adjoint);
  reference::spread_forces(g, X, F, b, WallSpreading::mirror);
  EXPECT_EQ(a, b);
  const WallExchange W = ibm::direct_wall_force(X, F, g.ny, WallSpreading::adjoint);
  EXPECT_EQ(W.top.x, 0.0);
  EXPECT_EQ(W.top.z, 0.0);
  EXPECT_EQ(W.bottom.y, 0.0);
}
