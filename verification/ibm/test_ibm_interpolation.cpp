// IBM interpolation v(X) = sum D u (paper eq. delta_f) with the wall ghost rule
// u_ghost = 2 u_wall - u(mirror): linear fields, Couette near and on the walls, a steady LBM
// Couette flow, periodic seams, and no reads outside the field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/ibm/delta_cosine4.hpp"
#include "core/ibm/interpolate_velocity.hpp"
#include "core/ibm/marker_stencil.hpp"
#include "reference/ibm_interpolation.hpp"
#include "verification/ibm/ibm_test_util.hpp"
#include "verification/lbm/channel.hpp"

using namespace rbc;
using test::kEps;

namespace {

// What the cosine kernel gives for a linear field: c + A (X + m), m_a = m(s_a) the first
// moment (delta_cosine4.hpp). m = 0 where every coordinate is a multiple of 1/2.
Vec3 linear_interpolant(Vec3 c, const double A[3][3], Vec3 X) {
  const ibm::MarkerStencil st = ibm::marker_stencil(X);
  const double p[3] = {X.x + ibm::first_moment_cosine4(st.x.s), X.y + ibm::first_moment_cosine4(st.y.s),
                       X.z + ibm::first_moment_cosine4(st.z.s)};
  return {c.x + A[0][0] * p[0] + A[0][1] * p[1] + A[0][2] * p[2],
          c.y + A[1][0] * p[0] + A[1][1] * p[1] + A[1][2] * p[2],
          c.z + A[2][0] * p[0] + A[2][1] * p[1] + A[2][2] * p[2]};
}

double max_abs_diff(Vec3 a, Vec3 b) {
  return std::fmax(std::fabs(a.x - b.x), std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}

}  // namespace

// Bulk (stencil inside the box, no wrap, no wall). Round-off: 64 products and sums of terms
// bounded by max|u|, with weights of relative error <= 16 eps (3 factors of <= 5 ulp):
// (64 + 16) eps max|u|, rounded up to 100 eps max|u|.
TEST(IbmInterpolation, LinearFieldBulk) {
  const Grid g{17, 12, 13};
  const double A[3][3] = {{0.3, -0.2, 0.1}, {0.05, 0.4, -0.3}, {-0.1, 0.25, 0.2}};
  const Vec3 c{0.7, -0.4, 0.2};
  const auto u = test::linear_field(g, c, A);
  const double umax = 0.7 + 0.6 * 17;
  auto X = test::random_markers(2000, {2.5, 2.5, 2.5}, {14.5, 9.5, 10.5}, 11);
  for (int i = 0; i < 200; ++i) X.push_back({2.5 + 0.5 * (i % 24), 2.5 + 0.5 * (i % 14), 2.5 + 0.5 * (i % 16)});
  std::vector<Vec3> v;
  reference::interpolate_velocities(u, g, {}, X, v);
  double err = 0, err_sym = 0, dev = 0;
  for (std::size_t m = 0; m < X.size(); ++m) {
    const Vec3 expected = linear_interpolant(c, A, X[m]);  // == c + A X at half-integer X
    const double e = max_abs_diff(v[m], expected);
    err = std::fmax(err, e);
    if (m >= 2000) err_sym = std::fmax(err_sym, e);
    const Vec3 lin{c.x + A[0][0] * X[m].x + A[0][1] * X[m].y + A[0][2] * X[m].z,
             c.y + A[1][0] * X[m].x + A[1][1] * X[m].y + A[1][2] * X[m].z,
             c.z + A[2][0] * X[m].x + A[2][1] * X[m].y + A[2][2] * X[m].z};
    if (m >= 2000) EXPECT_LE(max_abs_diff(v[m], lin), 100 * kEps * umax) << m;
    dev = std::fmax(dev, max_abs_diff(expected, lin));
  }
  std::printf("[ibm] linear field, bulk: |v - (c + A(X+m))| max %.2e (tol %.2e); |v - (c + A X)| "
              "generic X max %.3e (first-moment error); half-integer X exact to %.2e\n",
              err, 100 * kEps * umax, dev, err_sym);
  EXPECT_LE(err, 100 * kEps * umax);
}

// Couette u_z = U_b + (U_t - U_b) Y/ny with walls moving at U_t, U_b: the ghost rule extends
// the linear profile exactly, so up to and beyond the walls v = profile(Y + m(s_y)), exact at
// Y = 0, 1, ny-1, ny (s_y = 1/2) and v_x = v_y = 0 exactly. Same round-off bound as above.
TEST(IbmInterpolation, CouetteNearWallsGhostRule) {
  const Grid g{9, 10, 11};
  const double Ut = 0.031, Ub = -0.017;
  const auto u = test::couette_field(g, Ut, Ub);
  const double A[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, (Ut - Ub) / g.ny, 0}};
  auto X = test::random_markers(3000, {-20, -1, -20}, {40, 11, 40}, 5);
  std::vector<Vec3> Xw = {{3.3, 0, 4.1}, {-7.9, 1, 13.2}, {2.2, 9, -3.7}, {5.6, 10, 22.9}};
  X.insert(X.end(), Xw.begin(), Xw.end());
  std::vector<Vec3> v;
  reference::interpolate_velocities(u, g, {Ut, Ub}, X, v);
  const double tol = 100 * kEps * std::fmax(std::fabs(Ut), std::fabs(Ub));
  double err = 0;
  for (std::size_t m = 0; m < X.size(); ++m) {
    EXPECT_EQ(v[m].x, 0.0);
    EXPECT_EQ(v[m].y, 0.0);
    err = std::fmax(err, std::fabs(v[m].z - linear_interpolant({0, 0, Ub}, A, X[m]).z));
  }
  const std::size_t w0 = X.size() - 4;
  EXPECT_NEAR(v[w0].z, Ub, tol);                                     // on the bottom wall plane
  EXPECT_NEAR(v[w0 + 1].z, Ub + (Ut - Ub) * 1.0 / g.ny, tol);        // one spacing from it
  EXPECT_NEAR(v[w0 + 2].z, Ub + (Ut - Ub) * 9.0 / g.ny, tol);
  EXPECT_NEAR(v[w0 + 3].z, Ut, tol);                                 // on the top wall plane
  std::printf("[ibm] Couette with ghost rule, Y in [-1, ny+1]: max error %.2e (tol %.2e); "
              "on the walls %.1e, %.1e\n", err, tol, std::fabs(v[w0].z - Ub), std::fabs(v[w0 + 3].z - Ut));
  EXPECT_LE(err, tol);
}

// Steady LBM Couette (reference::LbmSolver, as test_couette.cpp). The LBM profile is linear to
// its own round-off bound 10 eps ny^2/nu U (test_couette.cpp); interpolation adds 100 eps U.
TEST(IbmInterpolation, MarkerInSteadyLbmCouette) {
  const Grid g{6, 12, 5};
  const double tau = 1.0, U = 0.02, gd = 2 * U / g.ny, nu = (tau - 0.5) / 3;
  reference::LbmSolver s(g, tau);
  s.set_populations(test::shear_state(g, std::vector<double>(g.ny, 0.0)));
  const int steps = static_cast<int>(45 / (nu * (M_PI / g.ny) * (M_PI / g.ny)));
  for (int n = 0; n < steps; ++n) s.step({U, -U});
  std::vector<double> rho, u;
  s.macroscopic(rho, u);
  const std::vector<Vec3> X = {{1.3, 1.0, 2.7}, {4.9, g.ny - 1.0, -3.2}, {0.2, 0.0, 7.7}, {3.6, 1.0 * g.ny, 1.1},
                               {2.5, 3.7, 2.5}};
  std::vector<Vec3> v;
  reference::interpolate_velocities(u, g, {U, -U}, X, v);
  const double tol = 10 * kEps * g.ny * g.ny / nu * U + 100 * kEps * U;
  for (int m = 0; m < 4; ++m) {
    EXPECT_NEAR(v[m].z, gd * (X[m].y - 0.5 * g.ny), tol) << "marker " << m;
    EXPECT_NEAR(v[m].x, 0.0, tol);
    EXPECT_NEAR(v[m].y, 0.0, tol);
  }
  const double generic = std::fabs(v[4].z - gd * (X[4].y - 0.5 * g.ny));
  std::printf("[ibm] steady LBM Couette: Y=1 err %.1e, Y=ny-1 %.1e, wall planes %.1e %.1e (tol %.1e); "
              "Y=3.7: %.3e = %.4f gd (first moment)\n",
              std::fabs(v[0].z - gd * (1 - 0.5 * g.ny)), std::fabs(v[1].z - gd * (g.ny - 1 - 0.5 * g.ny)),
              std::fabs(v[2].z + U), std::fabs(v[3].z - U), tol, generic, generic / gd);
}

// Periodic seams: a marker and its copy shifted by whole periods (exactly representable
// coordinates, so X - 1.5 is the same up to the shift) read the same nodes: bitwise equal.
TEST(IbmInterpolation, PeriodicInXAndZ) {
  const Grid g{7, 8, 9};
  auto u = test::random_markers(g.nodes(), {-1, -1, -1}, {1, 1, 1}, 3);  // any field
  std::vector<double> uf(3 * g.nodes());
  for (std::size_t n = 0; n < g.nodes(); ++n) {
    uf[n] = u[n].x;
    uf[g.nodes() + n] = u[n].y;
    uf[2 * g.nodes() + n] = u[n].z;
  }
  std::vector<Vec3> X, Xs;
  for (int i = 0; i < 64; ++i) {
    const Vec3 p{(i % 8) * 0.875 + 0.125, 1.5 + (i % 5), (i % 9) * 1.0078125};
    X.push_back(p);
    Xs.push_back({p.x + 7 * (i % 3 - 1) * 3, p.y, p.z - 9 * (i % 4) * 5});
  }
  std::vector<Vec3> v, vs;
  reference::interpolate_velocities(uf, g, {0.01, -0.02}, X, v);
  reference::interpolate_velocities(uf, g, {0.01, -0.02}, Xs, vs);
  for (std::size_t m = 0; m < X.size(); ++m) {
    EXPECT_EQ(v[m].x, vs[m].x);
    EXPECT_EQ(v[m].y, vs[m].y);
    EXPECT_EQ(v[m].z, vs[m].z);
  }
}

// Nothing outside the field is read: the field sits between NaN guards; markers at the walls,
// one spacing beyond them and across both seams must give finite velocities. Markers further
// than one spacing beyond a wall are refused.
TEST(IbmInterpolation, ReadsOnlyTheField) {
  const Grid g{5, 6, 4};
  const std::size_t N = g.nodes(), pad = 4096;
  std::vector<double> buf(3 * N + 2 * pad, std::nan(""));
  const auto u = test::couette_field(g, 0.01, -0.01);
  std::copy(u.begin(), u.end(), buf.begin() + pad);
  std::vector<Vec3> X = {{-0.01, -1, -0.01}, {5.01, 7, 4.01}, {-100.3, 0, 77.7}, {2.5, 3, -0.7}, {4.99, 6, 3.99}};
  std::vector<Vec3> v;
  reference::interpolate_velocities(buf.data() + pad, g, {0.01, -0.01}, X, v);
  for (const Vec3& w : v) EXPECT_TRUE(std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z));
  EXPECT_THROW(reference::interpolate_velocities(u, g, {}, {{1, -1.01, 1}}, v), std::domain_error);
  EXPECT_THROW(reference::interpolate_velocities(u, g, {}, {{1, 7.01, 1}}, v), std::domain_error);
  EXPECT_THROW(reference::interpolate_velocities(u, g, {}, {{1, std::nan(""), 1}}, v), std::domain_error);
  EXPECT_THROW(reference::interpolate_velocities(u, Grid{5, 3, 4}, {}, {}, v), std::invalid_argument);
}

// interpolate_velocity walks the rows of each axis once; the result must be the entry-by-entry
// sum over ibm::stencil_node (the order and weights spreading uses) bit for bit, including
// ghost rows at both walls and markers several periods across the seams.
TEST(IbmInterpolation, EqualsTheStencilNodeSumBitForBit) {
  // Also the packed layout u[n] = (ux, uy, uz) (the GPU's, DeviceFluid::device_velocity):
  // the same doubles, so the same sum bit for bit.
  const Grid g{9, 7, 6};
  const std::size_t N = g.nodes();
  std::vector<double> u(3 * N);
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = std::sin(0.37 * static_cast<double>(i)) * (1 + i % 7);
  const std::vector<Vec3> packed = ibm::packed_velocity(u);
  const double top = 0.013, bottom = -0.021;
  int checked = 0;
  for (double X : {-20.3, 0.2, 4.71, 8.99})
    for (double Y : {-0.9, 0.0, 0.45, 3.3, 6.5, 7.0, 7.8})
      for (double Z : {-13.1, 0.5, 5.97, 17.2}) {
        const Vec3 P{X, Y, Z};
        const ibm::MarkerStencil st = ibm::marker_stencil(P);
        Vec3 v{0, 0, 0};
        for (int k = 0; k < ibm::kStencilNodes; ++k) {
          const ibm::StencilNode e = ibm::stencil_node(st, g, k);
          double ux = u[e.node], uy = u[N + e.node], uz = u[2 * N + e.node];
          if (e.side != 0) ux = -ux, uy = -uy, uz = 2.0 * (e.side > 0 ? top : bottom) - uz;
          v.x += e.D * ux, v.y += e.D * uy, v.z += e.D * uz;
        }
        const Vec3 w = ibm::interpolate_velocity(u.data(), g, top, bottom, P);
        EXPECT_EQ(w.x, v.x) << X << " " << Y << " " << Z;
        EXPECT_EQ(w.y, v.y);
        EXPECT_EQ(w.z, v.z);
        const Vec3 p = ibm::interpolate_velocity(packed.data(), g, top, bottom, P);
        EXPECT_EQ(p.x, v.x);
        EXPECT_EQ(p.y, v.y);
        EXPECT_EQ(p.z, v.z);
        ++checked;
      }
  EXPECT_EQ(checked, 112);
}
